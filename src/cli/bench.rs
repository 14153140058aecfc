//! `phong-lab bench`: the stress scene (`scenes::stress`) — N UV spheres sharing one mesh and
//! one material in a grid, lit by K lights — rendered headless; prints one JSON line
//! with the frame times. Each timed frame includes the GPU's work for it (the device is waited
//! for after every frame); the frames that compile pipelines and a few more are not timed.

use std::time::{Duration, Instant};

use bevy::prelude::*;
use serde_json::json;

use super::{CliError, args::BenchArgs};
use crate::{
    PhongLabPlugin,
    headless::HeadlessApp,
    material::LightingSettings,
    scenes::stress::{self, StressMaterial, StressScene},
    text::value_name,
};

/// Frames run after the first complete one and before the timed ones.
pub const WARMUP_FRAMES: u32 = 5;

/// `phong-lab bench`: builds the stress scene, times its frames and returns the JSON line
/// (`{"material", "shading", "bodies", …}`); `extend` adds an outside crate's plugins, so
/// the app timed is the one it runs.
pub fn run(args: &BenchArgs, extend: &dyn Fn(&mut App)) -> Result<serde_json::Value, CliError> {
    let stress = StressScene {
        bodies: args.bodies,
        lights: args.lights,
        material: args.material,
        texture: args.texture.clone().map(|name| (name, args.filter)),
        light_kind: args.light_kind,
        no_lighting: args.no_lighting,
    };
    let stress_texture = stress.texture.clone();
    let settings = LightingSettings {
        shading: args.shading,
        compare: args.compare,
        ..default()
    };
    let mut formula = super::formula_plugin(args.formula.as_deref())?;
    let start = Instant::now();
    let mut harness = HeadlessApp::new(args.width, args.height, |app| {
        app.add_plugins(PhongLabPlugin);
        extend(app);
        app.insert_resource(settings)
            .add_plugins(stress::plugin(stress));
        if let Some(formula) = formula.take() {
            app.add_plugins(formula);
        }
    });
    let failed = |e: crate::headless::HeadlessError| CliError::failed(format!("error: {e}"));
    harness.run_until_ready().map_err(failed)?;
    harness.wait_for_gpu().map_err(failed)?;
    let first_frame = start.elapsed();
    for _ in 0..WARMUP_FRAMES {
        harness.step();
        harness.wait_for_gpu().map_err(failed)?;
    }
    let mut times: Vec<Duration> = Vec::with_capacity(args.frames as usize);
    for _ in 0..args.frames {
        let frame = Instant::now();
        harness.step();
        harness.wait_for_gpu().map_err(failed)?;
        times.push(frame.elapsed());
    }
    times.sort();
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    // Nearest rank: the smallest time at or above that fraction of the frames.
    let rank = |fraction: f64| {
        let index = ((fraction * times.len() as f64).ceil() as usize).clamp(1, times.len()) - 1;
        ms(times[index])
    };
    Ok(json!({
        "material": value_name(args.material),
        "texture": stress_texture.as_ref().map(|(name, filter)| format!("{name} ({})", value_name(*filter))),
        "shading": value_name(settings.shading),
        "compare": args.compare,
        "formula": args.formula.as_ref().map(|file| file.display().to_string()),
        "bodies": args.bodies,
        "lights": args.lights,
        "light_kind": value_name(args.light_kind),
        "lighting": !(args.no_lighting && args.material == StressMaterial::Phong),
        "width": args.width,
        "height": args.height,
        "frames": args.frames,
        "adapter": harness.adapter_name(),
        "first_frame_ms": ms(first_frame),
        "median_frame_ms": rank(0.5),
        "p95_frame_ms": rank(0.95),
    }))
}
