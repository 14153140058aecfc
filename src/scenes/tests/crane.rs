//! Every key of the crane table through the real input path, in a headless app that renders
//! nothing, with exact 1/60 s frames.

use bevy::prelude::*;

use super::*;
use crate::headless::{FRAME_TIME, HeadlessApp};
use crate::scenes::tests::{
    camera_orbit, keys, scene_app, snapshot, the_light as light, transform_of,
};

fn crane() -> HeadlessApp {
    scene_app(SCENE)
}

fn motion(app: &HeadlessApp) -> CraneMotion {
    app.world().resource::<CraneMotion>().clone()
}

fn arm_angle(app: &HeadlessApp) -> f32 {
    app.world().resource::<ArmAngle>().0
}

fn arm_rotations(app: &mut HeadlessApp) -> Vec<(f32, f32)> {
    let world = app.world_mut();
    let mut arms: Vec<(f32, f32)> = world
        .query::<(&ArmPivot, &Transform)>()
        .iter(world)
        .map(|(pivot, t)| {
            (
                pivot.side,
                t.rotation.to_euler(EulerRot::ZYX).0.to_degrees(),
            )
        })
        .collect();
    arms.sort_by(|a, b| b.0.total_cmp(&a.0));
    arms
}

fn seconds(frames: f32) -> f32 {
    frames * FRAME_TIME.as_secs_f32()
}

#[test]
fn starts_still_with_the_light_at_the_top_right() {
    let mut app = crane();
    let start = snapshot(&mut app);
    app.step_frames(30);
    assert_eq!(snapshot(&mut app), start, "nothing moves by itself");
    assert_eq!(motion(&app), CraneMotion::default());
    // Top right as the start camera sees it: right of and above the screen centre.
    let camera = camera_start();
    let local = camera.rotation.inverse() * (LIGHT_START - camera.translation);
    assert!(local.x > 0.0 && local.y > 0.0 && local.z < 0.0, "{local}");
}

#[test]
fn m_and_shift_m_toggle_the_light() {
    let mut app = crane();
    keys(&mut app, "m");
    assert!(!light(&mut app).0.on);
    keys(&mut app, "m");
    assert!(light(&mut app).0.on);
    keys(&mut app, "M");
    assert!(!light(&mut app).0.on, "either key toggles");
    let (light_now, _, position) = light(&mut app);
    assert_eq!(light_now.color, Vec3::ONE);
    assert_eq!(position, LIGHT_START);
}

#[test]
fn c_and_shift_c_cycle_the_light_colour() {
    let mut app = crane();
    keys(&mut app, "c c");
    assert_eq!(light(&mut app).0.color, Vec3::new(0.0, 1.0, 1.0));
    keys(&mut app, "C");
    assert_eq!(light(&mut app).0.color, Vec3::new(1.0, 1.0, 0.0));
}

#[test]
fn r_revolves_the_light_about_the_centres_y_axis() {
    let mut app = crane();
    let axis_distance = |p: Vec3| Vec2::new(p.x - SCREEN_CENTRE.x, p.z - SCREEN_CENTRE.z).length();
    keys(&mut app, "r wait=59");
    let (_, rig, after) = light(&mut app);
    assert_eq!(rig.revolving, Some(Sign::Plus));
    let angle = |p: Vec3| p.x.atan2(p.z);
    let expected =
        crate::scenes::kit::light::LIGHT_REVOLUTION_DEG_PER_S.to_radians() * seconds(60.0);
    assert!((angle(after) - angle(LIGHT_START) - expected).abs() < 1e-3);
    assert!((axis_distance(after) - axis_distance(LIGHT_START)).abs() < 1e-4);
    assert!((after.y - LIGHT_START.y).abs() < 1e-5);
    keys(&mut app, "R wait=5");
    assert_eq!(light(&mut app).1.revolving, Some(Sign::Minus));
    assert!(angle(light(&mut app).2) < angle(after));
}

#[test]
fn b_drives_the_lower_body_along_x_and_it_stays_on_the_floor() {
    let mut app = crane();
    keys(&mut app, "b wait=29");
    // 30 frames at LOWER_BODY_SPEED.
    let x = transform_of::<LowerBody>(&mut app).translation.x;
    assert!((x - LOWER_BODY_SPEED * seconds(30.0)).abs() < 1e-4, "{x}");
    keys(&mut app, "b");
    assert_eq!(motion(&app).lower_body, None, "the same key again stops");
    let stopped = transform_of::<LowerBody>(&mut app).translation;
    app.step_frames(10);
    assert_eq!(transform_of::<LowerBody>(&mut app).translation, stopped);
    keys(&mut app, "B wait=10");
    assert!(
        transform_of::<LowerBody>(&mut app).translation.x < stopped.x,
        "B goes −x"
    );
    // Long enough to reach the edge from anywhere.
    keys(&mut app, "wait=600");
    let lower = transform_of::<LowerBody>(&mut app).translation;
    assert!(
        (lower.x + lower_body_limit()).abs() < 1e-5,
        "stopped at the edge: {lower}"
    );
    assert!(lower.x - LOWER_BODY_SIZE.x / 2.0 >= -FLOOR_HALF_SIZE - 1e-5);
    assert_eq!(lower.y, LOWER_BODY_SIZE.y / 2.0, "on the floor");
    assert_eq!(motion(&app).lower_body, None);
}

#[test]
fn n_turns_the_middle_body_and_carries_the_arms() {
    let mut app = crane();
    let world = app.world_mut();
    let arm_world = |world: &mut World| {
        world
            .query::<(&Name, &GlobalTransform)>()
            .iter(world)
            .find(|(n, _)| n.as_str() == "left arm")
            .map(|(_, t)| t.translation())
            .unwrap()
    };
    let arm_before = arm_world(world);
    keys(&mut app, "n wait=29");
    let yaw = transform_of::<MiddleBody>(&mut app)
        .rotation
        .to_euler(EulerRot::YXZ)
        .0;
    let expected = MIDDLE_DEG_PER_S.to_radians() * seconds(30.0);
    assert!((yaw - expected).abs() < 1e-4, "{yaw} vs {expected}");
    // The arm turned with it about the middle body's vertical axis.
    let middle = transform_of::<LowerBody>(&mut app).translation;
    let arm_after = arm_world(app.world_mut());
    let turned = Quat::from_rotation_y(yaw) * (arm_before - middle) + middle;
    assert!(
        (arm_after - turned).length() < 1e-4,
        "{arm_after} vs {turned}"
    );
    keys(&mut app, "N");
    assert_eq!(motion(&app).middle_body, Some(Sign::Minus));
    keys(&mut app, "N");
    assert_eq!(motion(&app).middle_body, None);
    assert_eq!(
        transform_of::<LowerBody>(&mut app).translation,
        middle,
        "the lower body stays"
    );
}

#[test]
fn t_swings_the_arms_in_opposite_directions_within_90_degrees() {
    let mut app = crane();
    keys(&mut app, "t");
    let mut max: f32 = 0.0;
    let mut min: f32 = 0.0;
    for _ in 0..400 {
        app.step();
        let angle = arm_angle(&app);
        max = max.max(angle);
        min = min.min(angle);
        let arms = arm_rotations(&mut app);
        assert!((arms[0].1 + arms[1].1).abs() < 1e-3, "mirrored: {arms:?}");
        assert!(
            (arms[0].1 - angle).abs() < 1e-3,
            "left arm follows the angle"
        );
        assert!(angle.abs() <= ARM_LIMIT_DEG + 1e-4, "{angle}");
    }
    assert!(
        (max - ARM_LIMIT_DEG).abs() < 1e-3 && (min + ARM_LIMIT_DEG).abs() < 1e-3,
        "it swings the full range"
    );
    keys(&mut app, "s");
    let stopped = arm_angle(&app);
    app.step_frames(10);
    assert_eq!(arm_angle(&app), stopped, "s stops the arms");
    keys(&mut app, "T wait=5");
    assert!(arm_angle(&app) < stopped, "T swings the other way");
}

/// `t` again stops the arms, also once they have turned back at +90° and swing the − way
/// (the bug was that `t` then reversed them); `T` while `t`'s swing runs swings them − at once.
#[test]
fn the_same_key_stops_the_arms_whichever_way_they_swing() {
    let mut app = crane();
    keys(&mut app, "t");
    // 90° at 60°/s is 1.5 s; 2 s in, the swing has turned back and goes down.
    app.step_frames(120);
    let before = arm_angle(&app);
    app.step();
    assert!(arm_angle(&app) < before, "turned back at +90°");
    keys(&mut app, "t");
    assert_eq!(motion(&app).arms, None, "t stops the swing");
    let stopped = arm_angle(&app);
    app.step_frames(30);
    assert_eq!(arm_angle(&app), stopped, "and the arms stay");
    keys(&mut app, "t");
    app.step_frames(10);
    let rising = arm_angle(&app);
    keys(&mut app, "T");
    app.step_frames(5);
    assert!(arm_angle(&app) < rising, "T swings the − way");
    assert_eq!(motion(&app).arms, Some(Sign::Minus));
    keys(&mut app, "T");
    assert_eq!(motion(&app).arms, None, "T again stops it");
}

#[test]
fn z_x_and_y_move_and_turn_the_camera() {
    let mut app = crane();
    let start = camera_start();
    keys(&mut app, "z z x");
    let camera = transform_of::<CraneCamera>(&mut app);
    assert!(
        (camera.translation - (start.translation + Vec3::new(CAMERA_STEP, 0.0, 2.0 * CAMERA_STEP)))
            .length()
            < 1e-5
    );
    assert_eq!(camera.rotation, start.rotation, "moving does not turn");
    keys(&mut app, "Z Z X");
    assert!(
        (transform_of::<CraneCamera>(&mut app).translation - start.translation).length() < 1e-5
    );
    keys(&mut app, "y");
    let turned = transform_of::<CraneCamera>(&mut app);
    assert!(
        turned.rotation.angle_between(start.rotation) > 0.5 * CAMERA_TURN_STEP_DEG.to_radians(),
        "y turns the camera"
    );
    let expected = Quat::from_rotation_y(CAMERA_TURN_STEP_DEG.to_radians()) * start.rotation;
    assert!(
        turned.rotation.angle_between(expected) < 1e-4,
        "about its own (vertical) y axis"
    );
    assert!(
        (turned.translation - start.translation).length() < 1e-5,
        "turning does not move"
    );
    keys(&mut app, "Y");
    assert!(
        transform_of::<CraneCamera>(&mut app)
            .rotation
            .angle_between(start.rotation)
            < 1e-4
    );
}

#[test]
fn a_orbits_the_camera_at_a_constant_distance_from_the_centres_axis() {
    let mut app = crane();
    let axis_distance = |p: Vec3| Vec2::new(p.x - SCREEN_CENTRE.x, p.z - SCREEN_CENTRE.z).length();
    let start = transform_of::<CraneCamera>(&mut app).translation;
    keys(&mut app, "a");
    for _ in 0..90 {
        app.step();
        let position = transform_of::<CraneCamera>(&mut app).translation;
        assert!((axis_distance(position) - axis_distance(start)).abs() < 1e-3);
        assert!((position.y - start.y).abs() < 1e-4);
    }
    let moved = transform_of::<CraneCamera>(&mut app);
    assert!((moved.translation - start).length() > 1.0);
    // Still looking at the centre's axis.
    let forward = moved.forward().as_vec3();
    let to_axis = SCREEN_CENTRE - moved.translation;
    assert!(forward.cross(to_axis).length() / to_axis.length() < 1e-3);
    keys(&mut app, "a");
    assert_eq!(camera_orbit(&mut app), None, "the same key again stops");
}

#[test]
fn s_stops_every_motion() {
    let mut app = crane();
    keys(&mut app, "b n t a r wait=10 S");
    assert_eq!(motion(&app), CraneMotion::default());
    assert_eq!(light(&mut app).1.revolving, None);
    let stopped = snapshot(&mut app);
    app.step_frames(20);
    assert_eq!(snapshot(&mut app), stopped);
}

#[test]
fn backspace_restores_the_start_state_exactly() {
    let mut app = crane();
    let start = snapshot(&mut app);
    keys(&mut app, "b n t a r c m z x y wait=45");
    assert_ne!(snapshot(&mut app), start);
    keys(&mut app, "Backspace");
    assert_eq!(snapshot(&mut app), start);
    app.step_frames(10);
    assert_eq!(snapshot(&mut app), start, "and nothing moves afterwards");
}

fn headlamp_state(app: &mut HeadlessApp) -> (PhongLight, Vec3, Vec3) {
    let world = app.world_mut();
    let (lamp, transform) = world
        .query_filtered::<(&PhongLight, &GlobalTransform), With<Headlamp>>()
        .single(world)
        .unwrap();
    let sample = lamp.world_sample(transform);
    (
        lamp.clone(),
        sample.position,
        sample.kind.direction().unwrap(),
    )
}

#[test]
fn h_switches_the_headlamp_a_spot_on_the_middle_body_pointing_20_degrees_down() {
    let mut app = crane();
    let (lamp, position, direction) = headlamp_state(&mut app);
    assert!(!lamp.on, "off at the start");
    assert_eq!((lamp.color, lamp.intensity), (Vec3::ONE, 4.0));
    assert_eq!(
        lamp.ambient_color(),
        Vec3::ZERO,
        "no ambient light of its own"
    );
    let LightKind::Spot {
        inner_deg,
        outer_deg,
        ..
    } = lamp.kind
    else {
        panic!("the headlamp is a spot: {:?}", lamp.kind);
    };
    assert_eq!((inner_deg, outer_deg), (15.0, 25.0));
    // On the middle body's front face (+z), pointing along its front and 20° down.
    let middle = transform_of::<MiddleBody>(&mut app);
    let lower = transform_of::<LowerBody>(&mut app);
    let front = lower.translation.y + middle.translation.y;
    assert!((position.y - front).abs() < 1e-5 && position.z > MIDDLE_BODY_SIZE.z / 2.0 - 1e-5);
    let down = 20f32.to_radians();
    assert!(
        direction.distance(Vec3::new(0.0, -down.sin(), down.cos())) < 1e-5,
        "{direction}"
    );
    keys(&mut app, "h");
    assert!(headlamp_state(&mut app).0.on);
    keys(&mut app, "H");
    assert!(!headlamp_state(&mut app).0.on);
    // The main light's keys leave it alone.
    keys(&mut app, "h m c");
    let (lamp, ..) = headlamp_state(&mut app);
    assert!(lamp.on && lamp.color == Vec3::ONE);
    assert!(!light(&mut app).0.on);
}

#[test]
fn the_headlamp_turns_with_the_middle_body_and_is_in_the_state() {
    let mut app = crane();
    keys(&mut app, "h n wait=89 n");
    let yaw = transform_of::<MiddleBody>(&mut app)
        .rotation
        .to_euler(EulerRot::YXZ)
        .0;
    let (_, position, direction) = headlamp_state(&mut app);
    let turned = Quat::from_rotation_y(yaw);
    let down = 20f32.to_radians();
    let expected = turned * Vec3::new(0.0, -down.sin(), down.cos());
    assert!(yaw.to_degrees() > 80.0, "{}", yaw.to_degrees());
    assert!(
        direction.distance(expected) < 1e-5,
        "{direction} against {expected}"
    );
    assert!(position.x > 0.5, "on the turned front: {position}");
    let report = snapshot(&mut app);
    assert_eq!(report["headlamp"]["on"], true);
    let reported: Vec<f32> =
        serde_json::from_value(report["headlamp"]["direction"].clone()).unwrap();
    assert!(Vec3::from_slice(&reported).distance(expected) < 1e-5);
    let reported: Vec<f32> =
        serde_json::from_value(report["headlamp"]["position"].clone()).unwrap();
    assert!(Vec3::from_slice(&reported).distance(position) < 1e-5);
    // The main light is what the report's `light` is.
    assert!(report["light"]["position"][0].as_f64().unwrap() > 3.9);
    keys(&mut app, "Backspace");
    assert!(!headlamp_state(&mut app).0.on, "Backspace switches it off");
}
