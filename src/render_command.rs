//! `phong-lab render`: one scene rendered headless to a PNG.

use std::path::Path;

use bevy::prelude::*;

use crate::{
    PhongLabPlugin,
    cli::{ProbeArgs, RenderArgs},
    headless::{HeadlessApp, HeadlessError},
    lighting::SurfaceCoefficients,
    material::{Lighting, PhongLight, Shading},
    scenes::{Scene, probe::ProbeSettings, report::scene_report},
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
}

impl RenderError {
    pub fn exit_code(&self) -> u8 {
        match self {
            RenderError::BadArgument(_) => 2,
            RenderError::Failed(_) => 1,
        }
    }
}

impl From<&ProbeArgs> for ProbeSettings {
    fn from(args: &ProbeArgs) -> Self {
        let defaults = ProbeSettings::default();
        let surface = defaults.surface;
        ProbeSettings {
            camera_position: args.camera.unwrap_or(defaults.camera_position),
            fov_degrees: args.fov.unwrap_or(defaults.fov_degrees),
            light_position: args.light_pos.unwrap_or(defaults.light_position),
            light: PhongLight {
                color: args.light_color.unwrap_or(defaults.light.color),
                intensity: args.light_intensity.unwrap_or(defaults.light.intensity),
                on: !args.light_off,
                ambient: None,
                attenuation: args.attenuation(),
            },
            surface: SurfaceCoefficients {
                color: args.object_color.unwrap_or(surface.color),
                ka: args.ka.unwrap_or(surface.ka),
                kd: args.kd.unwrap_or(surface.kd),
                ks: args.ks.unwrap_or(surface.ks),
                shininess: args.shininess.unwrap_or(surface.shininess),
            },
            show_marker: false,
            sphere: args.sphere.unwrap_or(defaults.sphere),
        }
    }
}

/// Checks what can be checked before any rendering, so a mistake costs nothing.
fn validate(args: &RenderArgs) -> Result<(), RenderError> {
    if args.scene != Scene::Probe && args.probe.any_given() {
        return Err(RenderError::BadArgument(format!(
            "error: the camera, light and material options set up --scene probe; --scene {} sets up its own",
            args.scene.name()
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
pub fn run(args: &RenderArgs) -> Result<u32, RenderError> {
    validate(args)?;
    let settings = ProbeSettings::from(&args.probe);
    let scene = args.scene;
    let mut harness = HeadlessApp::new(args.width, args.height, |app| {
        app.add_plugins(PhongLabPlugin)
            .insert_resource(settings)
            .insert_resource(Shading(args.lighting.shading()))
            .insert_resource(Lighting(args.lighting.options()))
            .insert_state(scene);
    });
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
