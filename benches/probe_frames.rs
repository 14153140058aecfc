//! Time to the first complete frame and the per-frame time of the probe, headless.
//!
//!     cargo bench --bench probe_frames
//!
//! Prints the numbers and writes them to `target/bench-probe-frames.txt`.

use std::{fmt::Write as _, time::Instant};

use bevy::prelude::*;
use phong_lab::{
    PhongLabPlugin,
    headless::HeadlessApp,
    scenes::{probe, probe::ProbeSettings},
};

const WIDTH: u32 = 640;
const HEIGHT: u32 = 480;
const FRAMES: u32 = 120;

fn main() {
    let start = Instant::now();
    let mut harness = HeadlessApp::new(WIDTH, HEIGHT, |app| {
        app.add_plugins(PhongLabPlugin)
            .insert_resource(ProbeSettings {
                light_position: Vec3::new(2.0, 2.0, 4.0),
                ..default()
            })
            .insert_state(probe::SCENE);
    });
    let built = start.elapsed();
    let warmup_frames = harness.run_until_ready().expect("the probe renders");
    let first_frame = start.elapsed();

    let frames_start = Instant::now();
    harness.step_frames(FRAMES);
    // Frames are rendered in step with the main world, but the GPU may lag: reading back the
    // last frame waits for all of them.
    harness.capture().expect("readback");
    let per_frame = frames_start.elapsed() / FRAMES;

    let adapter = harness.adapter_name();
    let mut report = String::new();
    writeln!(report, "probe {WIDTH}x{HEIGHT} on {adapter}").unwrap();
    writeln!(
        report,
        "app built:             {:>8.1} ms",
        built.as_secs_f64() * 1e3
    )
    .unwrap();
    writeln!(
        report,
        "first complete frame:  {:>8.1} ms after start ({warmup_frames} frames)",
        first_frame.as_secs_f64() * 1e3
    )
    .unwrap();
    writeln!(
        report,
        "per frame ({FRAMES} frames): {:>8.2} ms",
        per_frame.as_secs_f64() * 1e3
    )
    .unwrap();
    print!("{report}");
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .unwrap()
        .join("bench-probe-frames.txt");
    std::fs::write(&out, &report).unwrap();
    println!("written to {}", out.display());
}
