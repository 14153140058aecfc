//! `phong-lab render`: one scene rendered headless to a PNG.

use std::path::Path;

use bevy::prelude::*;

use crate::{
    PhongLabPlugin,
    cli::{RenderArgs, check_scene},
    headless::{HeadlessApp, HeadlessError},
    scenes::{open_scene, probe, probe::ProbeSettings, report::scene_report},
};

/// What went wrong, and the exit status it gets.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The person asked for something that cannot be done (exit status 2).
    #[error("{0}")]
    BadArgument(String),
    /// The render itself failed (exit status 1).
    #[error("{0}")]
    Failed(String),
    /// There is no GPU adapter to render with (exit status 3).
    #[error("{0}")]
    NoGpu(String),
}

impl RenderError {
    /// The process's exit status for this error.
    pub fn exit_code(&self) -> u8 {
        match self {
            RenderError::BadArgument(_) => 2,
            RenderError::Failed(_) => 1,
            RenderError::NoGpu(_) => 3,
        }
    }
}

/// Checks what can be checked before any rendering, so a mistake costs nothing.
fn validate(args: &RenderArgs) -> Result<(), RenderError> {
    if args.scene != probe::SCENE.name() && args.probe.any_given() {
        return Err(RenderError::BadArgument(format!(
            "error: the camera, light and material options set up --scene probe; --scene {} sets up its own",
            args.scene
        )));
    }
    if args
        .probe
        .camera
        .is_some_and(|camera| camera.length() < 1e-4)
    {
        return Err(RenderError::BadArgument(
            "error: invalid value for '--camera': the camera must not be at the origin it looks at"
                .into(),
        ));
    }
    if args.lighting.compare && !args.width.is_multiple_of(3) {
        return Err(RenderError::BadArgument(format!(
            "error: invalid value for '--width': --compare draws three views of --width ÷ 3 each; {} is not a multiple of 3",
            args.width
        )));
    }
    folder_exists(&args.out, "--out")?;
    if let Some(state) = &args.state {
        folder_exists(state, "--state")?;
    }
    let is_png = args
        .out
        .extension()
        .is_some_and(|ext| ext.eq_ignore_ascii_case("png"));
    if !is_png {
        return Err(RenderError::BadArgument(
            "error: invalid value for '--out': the file name must end in .png".into(),
        ));
    }
    Ok(())
}

/// The folder a file is to be written in must be there already.
fn folder_exists(path: &Path, argument: &str) -> Result<(), RenderError> {
    match path.parent().filter(|p| !p.as_os_str().is_empty()) {
        Some(directory) if !directory.is_dir() => Err(RenderError::BadArgument(format!(
            "error: invalid value for '{argument}': the folder {} does not exist",
            directory.display()
        ))),
        _ => Ok(()),
    }
}

/// Renders the scene and writes the PNG (and the state); returns how many frames were run.
///
/// The key script plays from the first frame; the image is of the first frame after it that
/// shows the whole scene (usually the script's last), and the state is of that same frame.
/// `extend` adds an outside crate's plugins (its scenes) to the app.
pub fn run(args: &RenderArgs, extend: &dyn Fn(&mut App)) -> Result<u32, RenderError> {
    validate(args)?;
    // A mistyped scene is refused before any GPU work.
    check_scene(&args.scene, extend).map_err(RenderError::BadArgument)?;
    let probe = ProbeSettings::try_from(&args.probe).map_err(RenderError::BadArgument)?;
    crate::app::check_gpu().map_err(RenderError::NoGpu)?;
    let mut unknown_scene = None;
    let mut harness = HeadlessApp::new(args.width, args.height, |app| {
        app.add_plugins(PhongLabPlugin)
            .insert_resource(probe)
            .insert_resource(args.lighting.settings());
        extend(app);
        unknown_scene = open_scene(app, &args.scene).err();
    });
    if let Some(error) = unknown_scene {
        return Err(RenderError::Failed(format!("error: {error}")));
    }
    let failed = |e: HeadlessError| RenderError::Failed(format!("error: {e}"));
    harness.run_script(args.keys.as_ref().map_or(&[], |script| &script.0));
    harness.finish_frame().map_err(failed)?;
    let image = harness.capture().map_err(failed)?;
    save_png(&image, &args.out)?;
    if let Some(path) = &args.state {
        let frames = harness.frames();
        let report = scene_report(harness.world_mut(), frames);
        let text = serde_json::to_string_pretty(&report).expect("the report is plain JSON");
        std::fs::write(path, text + "\n").map_err(|e| {
            RenderError::Failed(format!("error: could not write {}: {e}", path.display()))
        })?;
    }
    Ok(harness.frames())
}

fn save_png(image: &image::RgbaImage, path: &Path) -> Result<(), RenderError> {
    // Opaque output: the alpha channel carries nothing the formula computed.
    let rgb = image::DynamicImage::ImageRgba8(image.clone()).into_rgb8();
    rgb.save(path)
        .map_err(|e| RenderError::Failed(format!("error: could not write {}: {e}", path.display())))
}
