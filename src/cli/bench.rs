//! `phong-lab bench`: the stress scene (`scenes::stress`) — N UV spheres sharing one mesh and
//! one material in a grid, lit by K lights — rendered headless; prints one JSON line
//! with the frame times. Each timed frame includes the GPU's work for it (the device is waited
//! for after every frame); the frames that compile pipelines and a few more are not timed.

use std::time::{Duration, Instant};

use bevy::{input::ButtonState, prelude::*};
use serde_json::json;

use super::{CliError, args::BenchArgs};
use crate::{
    PhongLabPlugin,
    headless::HeadlessApp,
    input::keys::{KeyName, KeyStroke, send_key},
    material::{LightingSettings, RenderScale},
    play::{PlayHeader, record::Recorder},
    scenes::stress::{self, StressMaterial, StressScene},
    text::value_name,
};

/// Frames run after the first complete one and before the timed ones.
pub const WARMUP_FRAMES: u32 = 5;

/// The frames timed: the time to the first complete frame, and each timed frame's, sorted.
struct Timed {
    first_frame: Duration,
    times: Vec<Duration>,
    /// How much the resident memory grew over the timed frames.
    rss_growth_kib: Option<i64>,
}

impl Timed {
    /// The frame time at `fraction` of the frames, in milliseconds (nearest rank: the
    /// smallest time at or above that fraction).
    fn rank_ms(&self, fraction: f64) -> f64 {
        let count = self.times.len();
        let index = ((fraction * count as f64).ceil() as usize).clamp(1, count) - 1;
        self.times[index].as_secs_f64() * 1e3
    }
}

/// Runs the app until it shows the whole scene, a few frames more, then `frames` timed frames,
/// each waited for on the GPU. Recording, a key (`F9`, which no scene binds) goes down or up
/// before every timed frame, for the recorder to write.
fn time_frames(
    harness: &mut HeadlessApp,
    start: Instant,
    frames: u32,
    record: bool,
) -> Result<Timed, CliError> {
    let failed = |e: crate::headless::HeadlessError| CliError::failed(format!("error: {e}"));
    harness.run_until_ready().map_err(failed)?;
    harness.wait_for_gpu().map_err(failed)?;
    let first_frame = start.elapsed();
    for _ in 0..WARMUP_FRAMES {
        harness.step();
        harness.wait_for_gpu().map_err(failed)?;
    }
    if record {
        let settings = *harness.world().resource::<LightingSettings>();
        let mut recorder = harness.world_mut().resource_mut::<Recorder>();
        recorder.start(PlayHeader::default(), &settings);
    }
    let key = KeyStroke::key(KeyName::F(9));
    let rss_before = resident_kib();
    let mut times: Vec<Duration> = Vec::with_capacity(frames as usize);
    for index in 0..frames {
        if record {
            let state = [ButtonState::Pressed, ButtonState::Released][index as usize % 2];
            send_key(harness.world_mut(), &key, state);
        }
        let frame = Instant::now();
        harness.step();
        harness.wait_for_gpu().map_err(failed)?;
        times.push(frame.elapsed());
    }
    times.sort();
    let rss_growth_kib = resident_kib()
        .zip(rss_before)
        .map(|(after, before)| after as i64 - before as i64);
    Ok(Timed {
        first_frame,
        times,
        rss_growth_kib,
    })
}

/// `phong-lab bench`: builds the stress scene (or `--scene`'s), times its frames and returns
/// the JSON line (`{"material", "shading", "bodies", …}`); `extend` adds an outside crate's
/// plugins, so the app timed is the one it runs. `auto` render scale is the window's on an
/// adapter of `device_type`.
pub fn run(
    args: &BenchArgs,
    device_type: wgpu::DeviceType,
    extend: &dyn Fn(&mut App),
) -> Result<serde_json::Value, CliError> {
    let scale = args.render_scale(device_type);
    if let Some(scene) = &args.scene {
        return run_scene(scene, args, scale, extend);
    }
    let (Some(bodies), Some(material)) = (args.bodies, args.material) else {
        return Err(CliError::bad_argument(
            "error: bench needs --bodies N and --material M, or --scene NAME",
        ));
    };
    let stress = StressScene {
        bodies,
        lights: args.lights,
        material,
        texture: args.texture.clone().map(|name| (name, args.filter)),
        light_kind: args.light_kind,
        no_lighting: args.no_lighting,
    };
    let texture = stress
        .texture
        .as_ref()
        .map(|(name, filter)| format!("{name} ({})", value_name(*filter)));
    let mut formula = super::formula_plugin(args.formula.as_deref())?;
    let line = time_app(args, scale, extend, |app| {
        app.add_plugins(stress::plugin(stress));
        if let Some(formula) = formula.take() {
            app.add_plugins(formula);
        }
    })?;
    Ok(with_fields(
        line,
        json!({
            "material": value_name(material),
            "texture": texture,
            "bodies": bodies,
            "lights": args.lights,
            "light_kind": value_name(args.light_kind),
            "lighting": !(args.no_lighting && material == StressMaterial::Phong),
        }),
    ))
}

/// `bench --scene NAME`: a lab scene as the window draws it (its cameras, its views, at the
/// render scale), `exercise` for the exercise window on `--formula` (or exercise 4's reference).
fn run_scene(
    scene: &str,
    args: &BenchArgs,
    scale: f32,
    extend: &dyn Fn(&mut App),
) -> Result<serde_json::Value, CliError> {
    let exercise = exercise_window(scene, args)?;
    // The exercise window lights its views with its own file; a scene with `--formula`'s.
    let mut formula = match exercise {
        Some(_) => None,
        None => {
            super::check_scene(scene, extend)?;
            super::formula_plugin(args.formula.as_deref())?
        }
    };
    let line = time_app(args, scale, extend, |app| {
        if let Some(formula) = formula.take() {
            app.add_plugins(formula);
        }
        match exercise {
            Some(window) => {
                app.add_plugins(crate::exercise::window::plugin(window))
                    .insert_state(crate::exercise::window::SCENE);
            }
            None => {
                let _ = crate::scenes::open_scene(app, scene);
            }
        }
    })?;
    Ok(with_fields(line, json!({ "scene": scene })))
}

/// Builds the app of `args` (the lighting switches, render scale `scale`, then `scene`'s
/// plugins), times its frames and returns the fields every bench line has.
fn time_app(
    args: &BenchArgs,
    scale: f32,
    extend: &dyn Fn(&mut App),
    scene: impl FnOnce(&mut App),
) -> Result<serde_json::Value, CliError> {
    let settings = LightingSettings {
        shading: args.shading,
        compare: args.compare,
        ..default()
    };
    let start = Instant::now();
    let mut harness = HeadlessApp::new(args.width, args.height, |app| {
        app.add_plugins(PhongLabPlugin);
        if args.record {
            app.add_plugins(crate::play::record::plugin);
        }
        extend(app);
        app.insert_resource(settings)
            .insert_resource(RenderScale(scale));
        scene(app);
    });
    let timed = time_frames(&mut harness, start, args.frames, args.record)?;
    let recorded = args.record.then(|| {
        let steps = harness.world().resource::<Recorder>().steps();
        json!({ "steps": steps })
    });

    Ok(json!({
        "record": recorded,
        "rss_growth_kib": timed.rss_growth_kib,
        "shading": value_name(settings.shading),
        "compare": args.compare,
        "formula": args.formula.as_ref().map(|file| file.display().to_string()),
        "render_scale": scale,
        "width": args.width,
        "height": args.height,
        "frames": args.frames,
        "adapter": harness.adapter_name(),
        "first_frame_ms": timed.first_frame.as_secs_f64() * 1e3,
        "median_frame_ms": timed.rank_ms(0.5),
        "p95_frame_ms": timed.rank_ms(0.95),
    }))
}

/// This process's resident memory in KiB (Linux), for the memory a recording takes.
fn resident_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|line| line.starts_with("VmRSS:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// `line` with `more`'s fields added (both JSON objects).
fn with_fields(mut line: serde_json::Value, more: serde_json::Value) -> serde_json::Value {
    if let (Some(line), serde_json::Value::Object(more)) = (line.as_object_mut(), more) {
        line.extend(more);
    }
    line
}

/// Exercise 4's reference solution, built in, written to a file of its own for the exercise
/// window to follow (so that `bench --scene exercise` runs from any folder).
fn reference_file() -> Result<std::path::PathBuf, CliError> {
    const REFERENCE: &str = include_str!("../../tests/exercises/04-distance.wgsl");
    let folder = std::env::temp_dir().join(format!("phong-lab-bench-{}", std::process::id()));
    let file = folder.join("04-distance.wgsl");
    std::fs::create_dir_all(&folder)
        .and_then(|()| std::fs::write(&file, REFERENCE))
        .map_err(|e| CliError::failed(format!("error: {}: {e}", file.display())))?;
    Ok(file)
}

/// For `--scene exercise`: the exercise window on `--formula` (default: exercise 4's
/// reference solution, built in), not graded.
fn exercise_window(
    scene: &str,
    args: &BenchArgs,
) -> Result<Option<crate::exercise::window::ExerciseWindow>, CliError> {
    if scene != crate::exercise::window::SCENE.name() {
        return Ok(None);
    }
    let file = match &args.formula {
        Some(file) => file.clone(),
        None => reference_file()?,
    };
    let exercise = crate::exercise::scene_formula::check_formula_file(&file)
        .map_err(CliError::bad_argument)?;
    Ok(Some(crate::exercise::window::ExerciseWindow {
        exercise,
        file,
        lang: crate::text::Lang::En,
        graded: false,
        hint: crate::exercise::repair::Hint::default(),
    }))
}
