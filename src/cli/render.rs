//! `phong-lab render`: one scene rendered headless to a PNG.

use std::path::Path;

use bevy::prelude::*;

use super::{
    CliError,
    animation::{AnimationFormat, AnimationWriter},
    args::RenderArgs,
    check_scene,
};
use crate::{
    PhongLabPlugin,
    headless::{HeadlessApp, HeadlessError},
    play::Play,
    scenes::{kit::report::scene_report, open_scene, probe, probe::ProbeSettings},
};

/// Checks what can be checked before any rendering, so a mistake costs nothing.
fn validate(args: &RenderArgs) -> Result<(), CliError> {
    if args.scene != probe::SCENE.name() && args.probe.any_given() {
        return Err(CliError::bad_argument(format!(
            "error: the camera, light and material options set up --scene probe; --scene {} sets up its own",
            args.scene
        )));
    }
    if args
        .probe
        .camera
        .is_some_and(|camera| camera.length() < 1e-4)
    {
        return Err(CliError::bad_argument(
            "error: invalid value for '--camera': the camera must not be at the origin it looks at",
        ));
    }
    if args.lighting.compare && !args.width.is_multiple_of(3) {
        return Err(CliError::bad_argument(format!(
            "error: invalid value for '--width': --compare draws three views of --width ÷ 3 each; {} is not a multiple of 3",
            args.width
        )));
    }
    if let Some(out) = &args.out {
        folder_exists(out, "--out")?;
        if !out
            .extension()
            .is_some_and(|ext| ext.eq_ignore_ascii_case("png"))
        {
            return Err(CliError::bad_argument(
                "error: invalid value for '--out': the file name must end in .png",
            ));
        }
    }
    if let Some(state) = &args.state {
        folder_exists(state, "--state")?;
    }
    if let Some(animation) = &args.animation {
        folder_exists(animation, "--animation")?;
        if AnimationFormat::of(animation).is_none() {
            return Err(CliError::bad_argument(
                "error: invalid value for '--animation': the file name must end in .png (APNG) or .gif",
            ));
        }
        if args.keys.as_ref().is_none_or(|play| play.frames() == 0) {
            return Err(CliError::bad_argument(
                "error: --animation animates a play: give --keys steps that run frames (wait=N, hold=KEY:N)",
            ));
        }
    }
    Ok(())
}

/// The folder a file is to be written in must be there already.
fn folder_exists(path: &Path, argument: &str) -> Result<(), CliError> {
    match path.parent().filter(|p| !p.as_os_str().is_empty()) {
        Some(directory) if !directory.is_dir() => Err(CliError::bad_argument(format!(
            "error: invalid value for '{argument}': the folder {} does not exist",
            directory.display()
        ))),
        _ => Ok(()),
    }
}

/// Renders the scene and writes the PNG (and the state, and the animation); returns how many
/// frames were run.
///
/// The play (`--keys`) runs from the first frame; the image is of the first frame after it
/// that shows the whole scene (usually the play's last), and the state is of that same frame.
/// `extend` adds an outside crate's plugins (its scenes) to the app.
pub fn run(args: &RenderArgs, extend: &dyn Fn(&mut App)) -> Result<u32, CliError> {
    validate(args)?;
    // A mistyped scene is refused before any GPU work; one the play's header names is said
    // where it is written.
    let header_scene = args.keys.as_ref().filter(|_| args.scene_from_play);
    check_scene(&args.scene, extend).map_err(|error| match header_scene {
        Some(play) => {
            let place = play.header_place("scene").unwrap_or_default();
            let why = error
                .line
                .split_once("'--scene': ")
                .map_or("", |(_, why)| why);
            CliError::bad_argument(format!("error: {place}: scene={}: {why}", args.scene))
        }
        None => error,
    })?;
    let probe = ProbeSettings::try_from(&args.probe).map_err(CliError::bad_argument)?;
    let mut formula = super::formula_plugin(args.lighting.formula.as_deref())?;
    crate::app::check_gpu().map_err(CliError::no_gpu)?;
    let mut unknown_scene = None;
    let mut harness = HeadlessApp::new(args.width, args.height, |app| {
        app.add_plugins(PhongLabPlugin)
            .insert_resource(probe)
            .insert_resource(args.lighting.settings())
            .insert_resource(crate::material::RenderScale(args.render_scale));
        if let Some(formula) = formula.take() {
            app.add_plugins(formula);
        }
        extend(app);
        unknown_scene = open_scene(app, &args.scene).err();
    });
    if let Some(error) = unknown_scene {
        return Err(CliError::failed(format!("error: {error}")));
    }
    let failed = |e: HeadlessError| CliError::failed(format!("error: {e}"));
    let play = args.keys.clone().unwrap_or_default();
    match &args.animation {
        Some(path) => animate(&mut harness, &play, args, path)?,
        None => harness
            .run_play(&play, |_| Ok(()))
            .map_err(|e| CliError::failed(format!("error: {e}")))?,
    }
    if let Some(out) = &args.out {
        harness.finish_frame().map_err(failed)?;
        let image = harness.capture().map_err(failed)?;
        save_png(&image, out)?;
    }
    if let Some(path) = &args.state {
        let frames = harness.frames();
        let report = scene_report(harness.world_mut(), frames);
        let text = serde_json::to_string_pretty(&report).expect("the report is plain JSON");
        std::fs::write(path, text + "\n").map_err(|e| {
            CliError::failed(format!("error: could not write {}: {e}", path.display()))
        })?;
    }
    Ok(harness.frames())
}

/// Plays `play`, writing every `--every`th frame (and the last) to the animation at `path`:
/// frame k of it is the image `render` of the play cut at frame k writes. A file left half
/// written by a failure is removed.
fn animate(
    harness: &mut HeadlessApp,
    play: &Play,
    args: &RenderArgs,
    path: &Path,
) -> Result<(), CliError> {
    let every = args.animation_every();
    let total = play.frames_run();
    let frames = total.div_ceil(u64::from(every)) as u32;
    let format = AnimationFormat::of(path).expect("validated");
    let size = (args.width, args.height);
    let could_not =
        |e: String| CliError::failed(format!("error: could not write {}: {e}", path.display()));
    let mut writer =
        AnimationWriter::create(path, format, size, frames, args.fps).map_err(could_not)?;
    let mut write_error = None;
    let played = harness.run_play(play, |harness| {
        let frame = u64::from(harness.frames());
        if frame.is_multiple_of(u64::from(every)) || frame == total {
            let image = harness.capture()?;
            if let Err(e) = writer.add(image) {
                write_error.get_or_insert(e);
            }
        }
        Ok(())
    });
    let finished = match (played, write_error) {
        (Err(e), _) => Err(CliError::failed(format!("error: {e}"))),
        (Ok(()), Some(e)) => Err(could_not(e)),
        (Ok(()), None) => writer.finish().map_err(could_not),
    };
    if finished.is_err() {
        let _ = std::fs::remove_file(path);
    }
    finished
}

fn save_png(image: &image::RgbaImage, path: &Path) -> Result<(), CliError> {
    // Opaque output: the alpha channel carries nothing the formula computed.
    let rgb = image::DynamicImage::ImageRgba8(image.clone()).into_rgb8();
    rgb.save(path)
        .map_err(|e| CliError::failed(format!("error: could not write {}: {e}", path.display())))
}
