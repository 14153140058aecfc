//! Every key of the snow table (`labs.md` §6) through the real input path, in a headless app
//! that renders nothing, with exact 1/60 s frames.

use bevy::prelude::*;

use super::*;
use crate::scenes::tests::{
    camera_orbit, keys, scene_app, snapshot, the_light, transform_of, world_position_of as body,
};
use crate::{
    headless::{FRAME_TIME, HeadlessApp},
    scenes::kit::light::LIGHT_REVOLUTION_DEG_PER_S,
};

fn snow() -> HeadlessApp {
    scene_app(SCENE)
}

/// The light, its rig and its position.
fn light(app: &mut HeadlessApp) -> (PhongLight, LightRig, Vec3) {
    the_light(app)
}

fn snowfall(app: &HeadlessApp) -> Snowfall {
    *app.world().resource::<Snowfall>()
}

fn flakes(app: &mut HeadlessApp) -> Vec<(Flake, Vec3)> {
    flakes_and_starts(app)
        .into_iter()
        .map(|(flake, _, now)| (flake, now))
        .collect()
}

/// Each flake, where it started and where it is.
fn flakes_and_starts(app: &mut HeadlessApp) -> Vec<(Flake, Vec3, Vec3)> {
    let world = app.world_mut();
    world
        .query::<(&Flake, &Start, &Transform)>()
        .iter(world)
        .map(|(flake, start, t)| (*flake, start.0.translation, t.translation))
        .collect()
}

fn camera(app: &mut HeadlessApp) -> Transform {
    transform_of::<SnowCamera>(app)
}

fn seconds(frames: f32) -> f32 {
    frames * FRAME_TIME.as_secs_f32()
}

/// The angle about +y (right-hand rule), from +x, in degrees.
fn angle_about_y(p: Vec3) -> f32 {
    (-p.z).atan2(p.x).to_degrees()
}

fn angle_difference(a: f32, b: f32) -> f32 {
    (a - b + 540.0).rem_euclid(360.0) - 180.0
}

#[test]
fn the_scene_is_set_up_as_the_lab_describes() {
    let mut app = snow();
    let (light_now, rig, position) = light(&mut app);
    assert!(
        (position - Vec3::new(-6.0622, 3.5, 0.0)).length() < 1e-3,
        "{position}"
    );
    assert_eq!(light_now.intensity, LIGHT_INTENSITY);
    assert_eq!(rig.revolving, None);
    assert!(snowfall(&app).falling, "the snow falls from the start");
    assert_eq!(body(&mut app, "centre"), Vec3::ZERO);
    let camera = camera(&mut app);
    assert_eq!(camera.translation, CAMERA_START);
    assert!(camera.forward().as_vec3().dot(-CAMERA_START.normalize()) > 0.9999);

    // 100 flakes, one mesh and one material between them, spread as §6 says.
    let world = app.world_mut();
    let shared: Vec<(AssetId<Mesh>, AssetId<PhongMaterial>, f32)> = world
        .query_filtered::<(&Mesh3d, &MeshMaterial3d<PhongMaterial>, &Transform), With<Flake>>()
        .iter(world)
        .map(|(mesh, material, t)| (mesh.id(), material.id(), t.scale.x))
        .collect();
    assert_eq!(shared.len(), SNOWFALL.count);
    assert!(shared.iter().all(|(m, _, _)| *m == shared[0].0));
    assert!(shared.iter().all(|(_, m, _)| *m == shared[0].1));
    assert!(shared.iter().all(|(_, _, r)| (0.06..=0.1).contains(r)));
    let material = world
        .resource::<Assets<PhongMaterial>>()
        .get(shared[0].1)
        .unwrap()
        .color
        .truncate();
    assert_eq!(material, Vec3::splat(0.9));
    for (flake, position) in flakes(&mut app) {
        assert!((0.5..=3.0).contains(&flake.speed));
        assert!(position.x.abs() <= 5.0 && position.z.abs() <= 5.0);
        assert!((FLOOR_Y..=SNOWFALL.top).contains(&position.y));
    }
}

#[test]
fn the_three_spheres_revolve_about_y_at_their_own_speeds() {
    let mut app = snow();
    let start: Vec<Vec3> = ORBITERS.iter().map(|s| body(&mut app, s.name)).collect();
    app.step_frames(60);
    for (spec, before) in ORBITERS.iter().zip(start) {
        let after = body(&mut app, spec.name);
        assert!(
            (after.length() - spec.orbit_radius).abs() < 1e-3,
            "{}",
            spec.name
        );
        assert!(after.y.abs() < 1e-5, "in the plane y = 0");
        let turned = angle_difference(angle_about_y(after), angle_about_y(before));
        let expected = spec.deg_per_s * seconds(60.0);
        assert!((turned - expected).abs() < 0.05, "{}: {turned}", spec.name);
    }
}

#[test]
fn flakes_fall_at_their_speed_and_re_enter_at_the_top() {
    let mut app = snow();
    let before = flakes(&mut app);
    app.step();
    for ((flake, was), (_, now)) in before.iter().zip(flakes(&mut app)) {
        let fell = was.y - flake.speed * FRAME_TIME.as_secs_f32();
        let expected = if fell <= FLOOR_Y { SNOWFALL.top } else { fell };
        assert!((now.y - expected).abs() < 1e-5);
        assert_eq!((now.x, now.z), (was.x, was.z), "x and z stay");
    }
    // Long enough for every flake to reach the floor at least once: all still in the air.
    let mut wrapped = [false; SNOWFALL.count];
    for _ in 0..(60 * 15) {
        let heights: Vec<f32> = flakes(&mut app).iter().map(|(_, p)| p.y).collect();
        app.step();
        for (index, (_, now)) in flakes(&mut app).iter().enumerate() {
            assert!((FLOOR_Y..=SNOWFALL.top).contains(&now.y));
            if now.y > heights[index] {
                wrapped[index] = true;
            }
        }
    }
    assert!(wrapped.iter().all(|w| *w), "every flake re-entered");
}

#[test]
fn space_stops_and_restarts_the_snow() {
    let mut app = snow();
    keys(&mut app, "Space");
    assert!(!snowfall(&app).falling);
    let still = flakes(&mut app);
    app.step_frames(20);
    assert_eq!(flakes(&mut app), still);
    keys(&mut app, "Space wait=5");
    assert!(snowfall(&app).falling);
    assert_ne!(flakes(&mut app), still);
}

#[test]
fn c_cycles_the_light_colour_and_m_switches_it() {
    let mut app = snow();
    keys(&mut app, "c");
    assert_eq!(light(&mut app).0.color, Vec3::new(1.0, 1.0, 0.0));
    keys(&mut app, "C C");
    assert_eq!(light(&mut app).0.color, Vec3::new(1.0, 0.0, 1.0));
    keys(&mut app, "m");
    assert!(!light(&mut app).0.on);
    keys(&mut app, "M");
    assert!(light(&mut app).0.on);
}

#[test]
fn r_revolves_the_light_about_z_and_s_stops_it() {
    let mut app = snow();
    keys(&mut app, "r wait=59");
    let (_, rig, after) = light(&mut app);
    assert_eq!(rig.revolving, Some(Sign::Plus));
    let (radius, angle) = light_orbit(after);
    assert!((radius - LIGHT_ORBIT_RADIUS).abs() < 1e-3);
    assert!(after.z.abs() < 1e-5, "in the xy plane");
    let expected = LIGHT_START_DEG + LIGHT_REVOLUTION_DEG_PER_S * seconds(60.0);
    assert!((angle - expected).abs() < 0.05, "{angle} vs {expected}");
    keys(&mut app, "s");
    let stopped = light(&mut app).2;
    app.step_frames(10);
    assert_eq!(light(&mut app).2, stopped);
    keys(&mut app, "R wait=30");
    assert!(
        light_orbit(light(&mut app).2).1 < light_orbit(stopped).1,
        "R turns back"
    );
    keys(&mut app, "R");
    assert_eq!(
        light(&mut app).1.revolving,
        None,
        "the same key again stops"
    );
    keys(&mut app, "r S");
    assert_eq!(light(&mut app).1.revolving, None, "S stops too");
}

#[test]
fn n_and_f_move_the_light_within_its_range() {
    let mut app = snow();
    keys(&mut app, "n n");
    let (radius, angle) = light_orbit(light(&mut app).2);
    assert!((radius - (LIGHT_ORBIT_RADIUS - 1.0)).abs() < 1e-4);
    assert!(
        (angle - LIGHT_START_DEG).abs() < 1e-3,
        "along the same line"
    );
    keys(&mut app, &"n ".repeat(20));
    assert!(
        (light_orbit(light(&mut app).2).0 - 2.0).abs() < 1e-4,
        "kept at 2"
    );
    keys(&mut app, &"f ".repeat(40));
    assert!(
        (light_orbit(light(&mut app).2).0 - 15.0).abs() < 1e-4,
        "kept at 15"
    );
}

#[test]
fn plus_and_minus_change_the_intensity_within_its_range() {
    let mut app = snow();
    keys(&mut app, "+ +");
    assert_eq!(light(&mut app).0.intensity, 9.0);
    keys(&mut app, &"- ".repeat(12));
    assert_eq!(light(&mut app).0.intensity, 0.0);
    keys(&mut app, &"+ ".repeat(25));
    assert_eq!(light(&mut app).0.intensity, 20.0);
}

#[test]
fn a_orbits_the_camera_about_y() {
    let mut app = snow();
    keys(&mut app, "a wait=59");
    assert_eq!(camera_orbit(&mut app), Some(Sign::Plus));
    let moved = camera(&mut app);
    let radius = |p: Vec3| Vec2::new(p.x, p.z).length();
    assert!((radius(moved.translation) - radius(CAMERA_START)).abs() < 1e-3);
    assert!((moved.translation.y - CAMERA_START.y).abs() < 1e-4);
    let turned = angle_difference(
        angle_about_y(moved.translation),
        angle_about_y(CAMERA_START),
    );
    assert!((turned - CAMERA_ORBIT_DEG_PER_S * seconds(60.0)).abs() < 0.05);
    keys(&mut app, "A");
    assert_eq!(camera_orbit(&mut app), Some(Sign::Minus));
    keys(&mut app, "A");
    assert_eq!(camera_orbit(&mut app), None);
}

#[test]
fn backspace_restores_the_start_state_exactly() {
    let mut app = snow();
    let start_light = light(&mut app);
    keys(&mut app, "r c m n f f + a Space wait=45");
    assert_ne!(light(&mut app), start_light);
    keys(&mut app, "Backspace");
    assert_eq!(light(&mut app), start_light);
    assert_eq!(camera(&mut app), camera_start());
    assert_eq!(snowfall(&app), SNOWFALL);
    // The reset comes in the press frame, before its motion; that frame and the release frame
    // move the snow and the spheres on from their start by two frames.
    let moved = 2.0 * FRAME_TIME.as_secs_f32();
    assert_eq!(camera_orbit(&mut app), None, "the orbit stopped");
    for (flake, start, now) in flakes_and_starts(&mut app) {
        // Two frames of the fall from the flake's start: only a flake that reaches the floor
        // in them is back at the top.
        let mut expected = start.y;
        for _ in 0..2 {
            expected -= flake.speed * FRAME_TIME.as_secs_f32();
            if expected <= FLOOR_Y {
                expected = SNOWFALL.top;
            }
        }
        assert!(
            (now.y - expected).abs() < 1e-4,
            "{now} from {start}, {flake:?}"
        );
        assert_eq!((now.x, now.z), (start.x, start.z));
    }
    for spec in ORBITERS {
        let angle = angle_about_y(body(&mut app, spec.name));
        let expected = spec.start_deg + spec.deg_per_s * moved;
        assert!(
            angle_difference(angle, expected).abs() < 0.01,
            "{}: {angle}",
            spec.name
        );
    }
}

#[test]
fn the_state_report_has_the_labs_fields() {
    let mut app = snow();
    keys(&mut app, "r wait=3");
    let report = snapshot(&mut app);
    assert_eq!(report["scene"], "snow");
    let names: Vec<&str> = report["bodies"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["centre", "red", "green", "blue"]);
    assert_eq!(report["snow"]["count"], 100);
    assert_eq!(report["snow"]["falling"], true);
    let lowest = report["snow"]["lowest_y"].as_f64().unwrap();
    let highest = report["snow"]["highest_y"].as_f64().unwrap();
    assert!(f64::from(FLOOR_Y) <= lowest && lowest < highest && highest <= f64::from(SNOWFALL.top));
    assert!((report["light_orbit"]["radius"].as_f64().unwrap() - 7.0).abs() < 1e-3);
    assert_eq!(report["light_orbit"]["revolving"], "+");
    let angle = report["light_orbit"]["angle_deg"].as_f64().unwrap();
    assert!(angle > 150.0 && angle < 155.0, "{angle}");
}
