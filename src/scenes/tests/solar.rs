//! Every key of the solar table through the real input path (keyboard messages), in a headless
//! app that renders nothing, with exact 1/60 s frames.

use std::f32::consts::PI;

use bevy::{
    input::{
        ButtonState,
        keyboard::{Key, KeyboardInput},
    },
    prelude::*,
};

use super::*;
use crate::PhongLabPlugin;
use crate::scenes::tests::{
    keys, scene_app, the_light as light, transform_of, world_position_of as body,
};
use crate::{
    headless::{FRAME_TIME, HeadlessApp, KeyStroke},
    material::{LightMarkerMaterial, MarkerEntity},
    scenes::kit::light::{LIGHT_PALETTE, LIGHT_REVOLUTION_DEG_PER_S},
};

fn solar() -> HeadlessApp {
    scene_app(SCENE)
}

fn root(app: &mut HeadlessApp) -> Transform {
    transform_of::<SolarRoot>(app)
}

fn orbit_group(app: &mut HeadlessApp) -> Transform {
    transform_of::<OrbitGroup>(app)
}

fn projection(app: &mut HeadlessApp) -> Projection {
    let world = app.world_mut();
    world
        .query_filtered::<&Projection, With<SolarCamera>>()
        .single(world)
        .unwrap()
        .clone()
}

fn state(app: &HeadlessApp) -> SolarState {
    app.world().resource::<SolarState>().clone()
}

const BODIES: [&str; 7] = [
    "sun", "planet-1", "planet-2", "planet-3", "moon-1", "moon-2", "moon-3",
];

fn all_bodies(app: &mut HeadlessApp) -> Vec<Vec3> {
    BODIES.iter().map(|name| body(app, name)).collect()
}

fn assert_close(a: Vec3, b: Vec3, what: &str) {
    assert!((a - b).length() < 1e-4, "{what}: {a} vs {b}");
}

/// The angle of `p` about the vertical axis through `centre`, growing counter-clockwise seen
/// from +y (a + rotation by the right-hand rule).
fn angle_about_y(p: Vec3, centre: Vec3) -> f32 {
    let d = p - centre;
    d.x.atan2(d.z)
}

#[test]
fn starts_still_with_the_light_in_front_and_its_marker() {
    let mut app = solar();
    let before = all_bodies(&mut app);
    app.step_frames(60);
    assert_eq!(
        all_bodies(&mut app),
        before,
        "lab 20: everything stands still"
    );
    let (_, rig, position) = light(&mut app);
    assert!(
        position.z > SUN_RADIUS && position.z < CAMERA_START.z,
        "between sun and camera"
    );
    assert_eq!(rig.revolving, None);
    let world = app.world_mut();
    let marker = world.query::<&MarkerEntity>().single(world).unwrap().0;
    assert!(
        world
            .get::<MeshMaterial3d<LightMarkerMaterial>>(marker)
            .is_some()
    );
    assert!(!state(&app).animating && !state(&app).wireframe && !state(&app).orthographic);
}

#[test]
fn c_and_shift_c_cycle_the_light_colour_and_nothing_else() {
    let mut app = solar();
    let (_, _, position) = light(&mut app);
    let bodies = all_bodies(&mut app);
    let names: Vec<&str> = LIGHT_PALETTE.iter().map(|entry| entry.name).collect();
    assert_eq!(names, ["white", "yellow", "cyan", "magenta"]);
    keys(&mut app, "c");
    assert_eq!(light(&mut app).0.color, Vec3::new(1.0, 1.0, 0.0));
    keys(&mut app, "C");
    assert_eq!(light(&mut app).0.color, Vec3::ONE, "C after c restores");
    keys(&mut app, "C");
    assert_eq!(
        light(&mut app).0.color,
        Vec3::new(1.0, 0.0, 1.0),
        "white's previous is magenta"
    );
    keys(&mut app, "c c c c");
    assert_eq!(
        light(&mut app).0.color,
        Vec3::new(1.0, 0.0, 1.0),
        "four steps go round"
    );
    let (light_now, _, position_now) = light(&mut app);
    assert_eq!(position_now, position);
    assert!(light_now.on);
    assert_eq!(all_bodies(&mut app), bodies);
}

#[test]
fn r_revolves_the_light_about_the_suns_y_axis_at_a_constant_distance() {
    let mut app = solar();
    let sun = body(&mut app, "sun");
    let (_, _, start) = light(&mut app);
    let radius = |p: Vec3| Vec2::new(p.x - sun.x, p.z - sun.z).length();
    keys(&mut app, "r wait=59");
    let (_, rig, after) = light(&mut app);
    assert_eq!(rig.revolving, Some(Sign::Plus));
    // The press frame and 59 more (the key is released at the start of the first wait frame):
    // 60 frames, one second, of revolution.
    let expected = LIGHT_REVOLUTION_DEG_PER_S.to_radians() * 60.0 * FRAME_TIME.as_secs_f32();
    let turned = angle_about_y(after, sun) - angle_about_y(start, sun);
    assert!(
        (turned - expected).abs() < 1e-3,
        "turned {turned}, expected {expected}"
    );
    assert!(
        (radius(after) - radius(start)).abs() < 1e-4,
        "distance to the axis"
    );
    assert!((after.y - start.y).abs() < 1e-5, "height");

    // R reverses, the same key again stops.
    keys(&mut app, "R wait=10");
    let (_, rig, reversed) = light(&mut app);
    assert_eq!(rig.revolving, Some(Sign::Minus));
    assert!(angle_about_y(reversed, sun) < angle_about_y(after, sun));
    keys(&mut app, "R");
    let (_, rig, stopped) = light(&mut app);
    assert_eq!(rig.revolving, None);
    app.step_frames(30);
    assert_eq!(light(&mut app).2, stopped, "stopped lights stay put");
    assert_eq!(body(&mut app, "sun"), sun, "the sun does not move");
}

#[test]
fn s_and_shift_s_stop_the_light() {
    for stop in ["s", "S"] {
        let mut app = solar();
        keys(&mut app, &format!("r wait=20 {stop}"));
        let (_, rig, stopped) = light(&mut app);
        assert_eq!(rig.revolving, None, "{stop}");
        app.step_frames(30);
        assert_eq!(light(&mut app).2, stopped, "{stop}: the light stays put");
    }
}

#[test]
fn p_and_shift_p_switch_orthographic_and_perspective() {
    let mut app = solar();
    assert!(matches!(projection(&mut app), Projection::Perspective(_)));
    keys(&mut app, "p");
    assert!(matches!(projection(&mut app), Projection::Orthographic(_)));
    assert!(state(&app).orthographic);
    keys(&mut app, "p");
    assert!(
        matches!(projection(&mut app), Projection::Orthographic(_)),
        "p again stays"
    );
    keys(&mut app, "P");
    assert!(matches!(projection(&mut app), Projection::Perspective(_)));
    assert!(!state(&app).orthographic);
}

#[test]
fn m_and_shift_m_switch_solid_and_wireframe_materials_without_new_assets() {
    let mut app = solar();
    let count = app.world().resource::<Assets<PhongMaterial>>().len();
    keys(&mut app, "M");
    assert!(state(&app).wireframe);
    let materials = app.world().resource::<Assets<PhongMaterial>>();
    assert!(materials.iter().all(|(_, m)| m.wireframe));
    assert_eq!(materials.len(), count);
    keys(&mut app, "m");
    let materials = app.world().resource::<Assets<PhongMaterial>>();
    assert!(materials.iter().all(|(_, m)| !m.wireframe));
    assert!(!state(&app).wireframe);
}

/// With the window's pipeline warm-up in the app (as the window runs), `M` turns the scene's
/// bodies to wireframe and leaves the warm-up materials as they were: each keeps one mode
/// compiled, solid or wireframe (the bug was that `M` flipped them too).
#[test]
fn m_leaves_the_pipeline_warm_up_alone() {
    use crate::material::warmup::{self, PipelineWarmup, WarmupMaterials};
    let mut app = HeadlessApp::simulation(|app| {
        app.add_plugins((PhongLabPlugin, warmup::plugin))
            .insert_state(SCENE);
    });
    app.step_frames(2);
    let flags = |app: &mut HeadlessApp| {
        let world = app.world_mut();
        let warm: Vec<_> = world
            .query_filtered::<&MeshMaterial3d<PhongMaterial>, With<PipelineWarmup>>()
            .iter(world)
            .map(|handle| handle.id())
            .collect();
        let materials = world.resource::<Assets<PhongMaterial>>();
        let warmup = world.resource::<WarmupMaterials>();
        let mut warm_flags: Vec<bool> = warm
            .iter()
            .map(|id| materials.get(*id).unwrap().wireframe)
            .collect();
        warm_flags.sort();
        let bodies: Vec<bool> = materials
            .iter()
            .filter(|(id, _)| !warmup.contains(*id))
            .map(|(_, m)| m.wireframe)
            .collect();
        (warm_flags, bodies)
    };
    let (warm_before, _) = flags(&mut app);
    assert!(
        warm_before.contains(&true) && warm_before.contains(&false),
        "{warm_before:?}"
    );
    keys(&mut app, "M");
    let (warm_after, bodies) = flags(&mut app);
    assert_eq!(warm_after, warm_before, "the warm-up keeps its modes");
    assert!(
        !bodies.is_empty() && bodies.iter().all(|w| *w),
        "the bodies are wireframe"
    );
}

#[test]
fn y_rotates_everything_about_the_suns_y_axis_and_moons_follow() {
    let mut app = solar();
    let before = all_bodies(&mut app);
    let light_before = light(&mut app).2;
    keys(&mut app, "y");
    let step = Quat::from_rotation_y(ROTATION_STEP_DEG.to_radians());
    for (name, (old, new)) in BODIES.iter().zip(before.iter().zip(all_bodies(&mut app))) {
        // The sun is at the root's origin: every body turns about its y axis.
        assert_close(new, step * *old, name);
    }
    keys(&mut app, "Y Y");
    let back = Quat::from_rotation_y(-ROTATION_STEP_DEG.to_radians());
    for (name, (old, new)) in BODIES.iter().zip(before.iter().zip(all_bodies(&mut app))) {
        assert_close(new, back * *old, name);
    }
    assert_eq!(
        light(&mut app).2,
        light_before,
        "the light is not one of the objects"
    );
}

#[test]
fn z_rotates_planets_moons_and_orbits_about_z_but_not_the_sun() {
    let mut app = solar();
    let before = all_bodies(&mut app);
    keys(&mut app, "z");
    let step = Quat::from_rotation_z(ROTATION_STEP_DEG.to_radians());
    let after = all_bodies(&mut app);
    assert_eq!(after[0], before[0], "the sun stays");
    for (name, (old, new)) in BODIES.iter().zip(before.iter().zip(after)).skip(1) {
        assert_close(new, step * *old, name);
    }
    let angle = orbit_group(&mut app).rotation.to_euler(EulerRot::XYZ).2;
    assert!((angle - ROTATION_STEP_DEG.to_radians()).abs() < 1e-5);
    keys(&mut app, "Z Z");
    let angle = orbit_group(&mut app).rotation.to_euler(EulerRot::XYZ).2;
    assert!(
        (angle + ROTATION_STEP_DEG.to_radians()).abs() < 1e-5,
        "Z turns the other way"
    );
}

#[test]
fn plus_minus_and_arrows_move_everything() {
    let mut app = solar();
    let before = all_bodies(&mut app);
    for (script, offset) in [
        ("Plus", Vec3::Z * MOVE_STEP),
        ("Minus Minus", -Vec3::Z * 2.0 * MOVE_STEP),
        ("Up", Vec3::Y * MOVE_STEP),
        ("Down Down", -Vec3::Y * 2.0 * MOVE_STEP),
        ("Left", -Vec3::X * MOVE_STEP),
        ("Right Right", Vec3::X * 2.0 * MOVE_STEP),
    ] {
        let start = all_bodies(&mut app);
        keys(&mut app, script);
        for (name, (old, new)) in BODIES.iter().zip(start.iter().zip(all_bodies(&mut app))) {
            assert_close(new, *old + offset, &format!("{script}: {name}"));
        }
    }
    // Net: z −0.5, y −0.5, x +0.5.
    assert_close(
        root(&mut app).translation,
        Vec3::new(0.5, -0.5, -0.5),
        "root",
    );
    assert_close(
        all_bodies(&mut app)[0],
        before[0] + Vec3::new(0.5, -0.5, -0.5),
        "sun",
    );
}

#[test]
fn held_keys_repeat_a_step_per_auto_repeat() {
    let mut app = solar();
    let stroke = KeyStroke::letter('y');
    let press = |repeat: bool| KeyboardInput {
        key_code: stroke.key_code,
        logical_key: Key::Character("y".into()),
        state: ButtonState::Pressed,
        text: None,
        repeat,
        window: Entity::PLACEHOLDER,
    };
    // Held: the press and two auto-repeats, then the release.
    for repeat in [false, true, true] {
        app.world_mut().write_message(press(repeat));
        app.step();
    }
    app.world_mut().write_message(KeyboardInput {
        state: ButtonState::Released,
        ..press(false)
    });
    app.step();
    let angle = root(&mut app).rotation.to_euler(EulerRot::YXZ).0;
    assert!(
        (angle - 3.0 * ROTATION_STEP_DEG.to_radians()).abs() < 1e-5,
        "{angle}"
    );
}

#[test]
fn space_starts_and_stops_the_revolutions() {
    let mut app = solar();
    let before = all_bodies(&mut app);
    keys(&mut app, "Space wait=30");
    assert!(state(&app).animating);
    let moving = all_bodies(&mut app);
    assert_eq!(moving[0], before[0], "the sun stays at the centre");
    for i in 1..BODIES.len() {
        assert!(
            (moving[i] - before[i]).length() > 0.1,
            "{} moves",
            BODIES[i]
        );
    }
    // Planets keep their distance to the sun, moons to their planets.
    for planet in 1..=3 {
        let d = (moving[planet] - moving[0]).length();
        assert!((d - PLANET_ORBIT_RADIUS).abs() < 1e-4);
        let m = (moving[planet + 3] - moving[planet]).length();
        assert!((m - MOON_ORBIT_RADIUS).abs() < 1e-4);
    }
    keys(&mut app, "Space");
    let stopped = all_bodies(&mut app);
    app.step_frames(20);
    assert_eq!(all_bodies(&mut app), stopped);
    assert!(!state(&app).animating);
}

#[test]
fn a_planets_revolution_is_its_orbit_planes_rotation() {
    // Planet 2's orbit is the xz plane tilted +45° about z: its revolution is a rotation about
    // that plane's y axis. `Space` starts it in its press frame and the release frame runs one
    // more; the second `Space` stops it in its own press frame: two frames of revolution.
    let mut app = solar();
    let start = body(&mut app, "planet-2");
    keys(&mut app, "Space");
    keys(&mut app, "Space");
    let turned = PLANET_DEG_PER_S.to_radians() * 2.0 * FRAME_TIME.as_secs_f32();
    let tilt = Quat::from_rotation_z(PI / 4.0);
    let expected = tilt * Quat::from_rotation_y(turned) * tilt.inverse() * start;
    assert_close(body(&mut app, "planet-2"), expected, "planet-2");
}

/// `t` dresses every body in its map (C = the texel: the colour goes white), the earth in
/// Natural Earth's 720 × 360 map; `T` brings the plain colours back as they started.
#[test]
fn t_puts_the_maps_on_and_shift_t_takes_them_off() {
    let mut app = solar();
    let looks = |app: &mut HeadlessApp| {
        let world = app.world_mut();
        let bodies: Vec<(String, Handle<PhongMaterial>)> = world
            .query_filtered::<(&Name, &MeshMaterial3d<PhongMaterial>), With<BodyLook>>()
            .iter(world)
            .map(|(name, m)| (name.to_string(), m.0.clone()))
            .collect();
        let materials = world.resource::<Assets<PhongMaterial>>();
        let images = world.resource::<Assets<Image>>();
        let mut looks: Vec<(String, Vec3, Option<UVec2>)> = bodies
            .into_iter()
            .map(|(name, handle)| {
                let m = materials.get(&handle).unwrap();
                let size = m.texture.as_ref().map(|t| images.get(t).unwrap().size());
                (name, m.color.truncate(), size)
            })
            .collect();
        looks.sort_by(|a, b| a.0.cmp(&b.0));
        looks
    };
    let start = looks(&mut app);
    assert_eq!(start.len(), 7, "the sun, three planets, three moons");
    assert!(
        start
            .iter()
            .all(|(_, color, map)| map.is_none() && *color != Vec3::ONE)
    );
    assert!(!state(&app).textures);
    keys(&mut app, "t");
    assert!(state(&app).textures);
    let dressed = looks(&mut app);
    assert!(
        dressed
            .iter()
            .all(|(_, color, map)| *color == Vec3::ONE && map.is_some())
    );
    let earth = dressed
        .iter()
        .find(|(name, _, _)| name == "planet-1")
        .unwrap();
    assert_eq!(
        earth.2,
        Some(UVec2::new(720, 360)),
        "the earth wears earth.png"
    );
    let report = crate::scenes::kit::report::scene_report(app.world_mut(), 0);
    assert_eq!(report["textures"], true);
    keys(&mut app, "T");
    assert_eq!(looks(&mut app), start, "the plain colours are back");
}
