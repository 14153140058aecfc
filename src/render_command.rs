//! `phong-lab render`: one scene rendered headless to a PNG.

use std::path::Path;

use bevy::prelude::*;

use crate::{
    PhongLabPlugin, cli::RenderArgs, headless::HeadlessApp, lighting::SurfaceCoefficients,
    material::PhongLight, scenes::probe::ProbeSettings,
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

impl From<&RenderArgs> for ProbeSettings {
    fn from(args: &RenderArgs) -> Self {
        ProbeSettings {
            camera_position: args.camera,
            fov_degrees: args.fov,
            light_position: args.light_pos,
            light: PhongLight {
                color: args.light_color,
                intensity: args.light_intensity,
                on: !args.light_off,
                ambient: None,
                attenuation: args.attenuation(),
            },
            surface: SurfaceCoefficients {
                color: args.object_color,
                ka: args.ka,
                kd: args.kd,
                ks: args.ks,
                shininess: args.shininess,
            },
            show_marker: false,
        }
    }
}

/// Checks what can be checked before any rendering, so a mistake costs nothing.
fn validate(args: &RenderArgs) -> Result<(), RenderError> {
    if args.camera.length() < 1e-4 {
        return Err(RenderError::BadArgument(
            "error: invalid value for '--camera': the camera must not be at the origin it looks at"
                .into(),
        ));
    }
    let directory = args.out.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(directory) = directory
        && !directory.is_dir()
    {
        return Err(RenderError::BadArgument(format!(
            "error: invalid value for '--out': the folder {} does not exist",
            directory.display()
        )));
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

/// Renders the scene and writes the PNG; returns how many frames were run.
pub fn run(args: &RenderArgs) -> Result<u32, RenderError> {
    validate(args)?;
    let settings = ProbeSettings::from(args);
    let scene = args.scene;
    let mut harness = HeadlessApp::new(args.width, args.height, |app| {
        app.add_plugins(PhongLabPlugin)
            .insert_resource(settings)
            .insert_state(scene);
    });
    harness
        .run_until_ready()
        .map_err(|e| RenderError::Failed(format!("error: {e}")))?;
    let image = harness
        .capture()
        .map_err(|e| RenderError::Failed(format!("error: {e}")))?;
    save_png(&image, &args.out)?;
    Ok(harness.frames())
}

fn save_png(image: &image::RgbaImage, path: &Path) -> Result<(), RenderError> {
    // Opaque output: the alpha channel carries nothing the formula computed.
    let rgb = image::DynamicImage::ImageRgba8(image.clone()).into_rgb8();
    rgb.save(path)
        .map_err(|e| RenderError::Failed(format!("error: could not write {}: {e}", path.display())))
}
