//! Every key of the winter table (`labs.md` §9) through the real input path, in a headless app
//! that renders nothing, with exact 1/60 s frames; the set-up and `--state` against §9's text.

use bevy::prelude::*;

use super::*;
use crate::input::keymap::Held;
use crate::scenes::tests::{keys, scene_app, snapshot, the_light, transform_of};
use crate::{
    headless::{FRAME_TIME, HeadlessApp},
    texture::filter_of,
};
use bevy::camera::primitives::MeshAabb;

fn winter() -> HeadlessApp {
    scene_app(SCENE)
}

fn state(app: &HeadlessApp) -> WinterState {
    app.world().resource::<WinterState>().clone()
}

fn camera(app: &mut HeadlessApp) -> Transform {
    transform_of::<WinterCamera>(app)
}

fn direction(app: &mut HeadlessApp) -> Vec3 {
    the_light(app)
        .0
        .kind
        .direction()
        .expect("a directional light")
}

fn named(app: &mut HeadlessApp, name: &str) -> Vec<Transform> {
    let world = app.world_mut();
    world
        .query::<(&Name, &Transform)>()
        .iter(world)
        .filter(|(n, _)| n.as_str() == name)
        .map(|(_, t)| *t)
        .collect()
}

fn flakes(app: &mut HeadlessApp) -> Vec<(Flake, Vec3, f32)> {
    let world = app.world_mut();
    world
        .query::<(&Flake, &Transform)>()
        .iter(world)
        .map(|(flake, t)| (*flake, t.translation, t.scale.x))
        .collect()
}

/// The filter each textured object's image is read with, by object name.
fn filters(app: &mut HeadlessApp) -> Vec<(String, TextureFilter)> {
    let world = app.world_mut();
    let handles: Vec<(String, Handle<PhongMaterial>)> = world
        .query::<(&Name, &MeshMaterial3d<PhongMaterial>)>()
        .iter(world)
        .map(|(name, material)| (name.to_string(), material.0.clone()))
        .collect();
    let materials = world.resource::<Assets<PhongMaterial>>();
    let images = world.resource::<Assets<Image>>();
    handles
        .into_iter()
        .filter_map(|(name, handle)| {
            let texture = materials.get(&handle)?.texture.clone()?;
            Some((name, filter_of(images.get(&texture)?)))
        })
        .collect()
}

#[test]
fn the_scene_is_set_up_as_lab_24_describes() {
    let mut app = winter();
    let (light, _, _) = the_light(&mut app);
    assert_eq!(
        light.kind,
        LightKind::Directional {
            direction: Vec3::new(-12.0, -8.0, -0.1)
        }
    );
    assert_eq!(
        (light.color, light.intensity, light.on),
        (Vec3::ONE, 1.0, true)
    );
    let camera = camera(&mut app);
    assert!(camera.translation.distance(Vec3::new(0.0, 3.0, 12.0)) < 1e-5);
    let towards = (Vec3::new(0.0, 1.5, 0.0) - camera.translation).normalize();
    assert!(camera.forward().as_vec3().dot(towards) > 0.99999);
    for (name, (radius, y)) in [
        ("snowman base", (1.0, 1.0)),
        ("snowman middle", (0.7, 2.5)),
        ("snowman head", (0.45, 3.55)),
    ] {
        assert_eq!(named(&mut app, name)[0].translation, Vec3::new(0.0, y, 0.0));
        let world = app.world_mut();
        let mesh = world
            .query::<(&Name, &Mesh3d)>()
            .iter(world)
            .find(|(n, _)| n.as_str() == name)
            .map(|(_, m)| m.0.clone())
            .unwrap();
        let aabb = world
            .resource::<Assets<Mesh>>()
            .get(&mesh)
            .unwrap()
            .compute_aabb()
            .unwrap();
        assert!((aabb.half_extents.y - radius).abs() < 1e-4, "{name}");
    }
    assert_eq!(named(&mut app, "eye").len(), 2);
    assert_eq!(named(&mut app, "button").len(), 3);
    let nose = named(&mut app, "nose")[0];
    assert!(
        (nose.rotation * Vec3::Y).distance(Vec3::Z) < 1e-6,
        "the nose points +z"
    );
    // Six cubes on the circle of radius 3.5 at y = 0.4, 60° apart from +x.
    let world = app.world_mut();
    let mut cubes: Vec<Vec3> = world
        .query_filtered::<&Transform, With<IceCube>>()
        .iter(world)
        .map(|t| t.translation)
        .collect();
    cubes.sort_by(|a, b| {
        (-a.z)
            .atan2(a.x)
            .rem_euclid(6.3)
            .total_cmp(&(-b.z).atan2(b.x).rem_euclid(6.3))
    });
    for (i, cube) in cubes.iter().enumerate() {
        let angle = (60.0 * i as f32).to_radians();
        let expected = Vec3::new(3.5 * angle.cos(), 0.4, -3.5 * angle.sin());
        assert!(cube.distance(expected) < 1e-5, "cube {i}: {cube}");
    }
    assert_eq!(cubes.len(), 6);
    // Ka is 0.2 for every material, the ice is translucent, the rest opaque.
    let world = app.world_mut();
    let used: Vec<(String, Handle<PhongMaterial>)> = world
        .query::<(&Name, &MeshMaterial3d<PhongMaterial>)>()
        .iter(world)
        .map(|(n, m)| (n.to_string(), m.0.clone()))
        .collect();
    let materials = world.resource::<Assets<PhongMaterial>>();
    for (name, handle) in used {
        let material = materials.get(&handle).unwrap();
        if name != "background" {
            assert_eq!(material.ka, 0.2, "{name}");
        }
        assert_eq!(material.translucent, name.starts_with("ice cube"), "{name}");
    }
}

#[test]
fn the_ground_is_20_by_20_with_the_snow_repeating_10_times() {
    let mut app = winter();
    let world = app.world_mut();
    let mesh = world
        .query::<(&Name, &Mesh3d)>()
        .iter(world)
        .find(|(n, _)| n.as_str() == "ground")
        .map(|(_, m)| m.0.clone())
        .unwrap();
    let mesh = world.resource::<Assets<Mesh>>().get(&mesh).unwrap();
    let aabb = mesh.compute_aabb().unwrap();
    assert_eq!(Vec3::from(aabb.center), Vec3::ZERO);
    assert_eq!(Vec3::from(aabb.half_extents), Vec3::new(10.0, 0.0, 10.0));
    let Some(bevy::mesh::VertexAttributeValues::Float32x2(uvs)) =
        mesh.attribute(Mesh::ATTRIBUTE_UV_0)
    else {
        panic!("the ground has UVs");
    };
    let (low, high) = uvs
        .iter()
        .flatten()
        .fold((f32::MAX, f32::MIN), |(l, h), &c| (l.min(c), h.max(c)));
    assert_eq!((low, high), (0.0, 10.0));
}

#[test]
fn two_hundred_flakes_fall_drift_and_re_enter_at_the_top() {
    let mut app = winter();
    let start = flakes(&mut app);
    assert_eq!(start.len(), 200);
    for (flake, position, radius) in &start {
        assert!((0.05..=0.08).contains(radius), "{radius}");
        assert!((0.5..=2.0).contains(&flake.speed), "{flake:?}");
        assert!(flake.drift.abs() <= 0.2, "{flake:?}");
        assert!(
            position.x.abs() <= 10.0 && position.z.abs() <= 10.0,
            "{position}"
        );
        assert!((0.0..=8.0).contains(&position.y), "{position}");
    }
    app.step_frames(60);
    let dt = FRAME_TIME.as_secs_f32();
    for ((flake, before, _), (_, after, _)) in start.iter().zip(flakes(&mut app)) {
        let mut y = before.y;
        for _ in 0..60 {
            y -= flake.speed * dt;
            if y <= 0.0 {
                y = 8.0;
            }
        }
        assert!((after.y - y).abs() < 1e-3, "{after} from {before}");
        // Drifting past an edge of the 20 × 20 ground, a flake comes back at the other one.
        let x = (before.x + 60.0 * dt * flake.drift + 10.0).rem_euclid(20.0) - 10.0;
        let apart = (after.x - x).abs();
        assert!(
            apart.min(20.0 - apart) < 1e-3,
            "{after} from {before}: x {x}"
        );
        assert!((-10.0..10.0).contains(&after.x), "{after}");
    }
}

#[test]
fn s_stops_and_restarts_the_snow() {
    let mut app = winter();
    keys(&mut app, "s");
    let still = flakes(&mut app);
    app.step_frames(20);
    assert_eq!(flakes(&mut app), still);
    assert!(!app.world().resource::<Snowfall>().falling);
    keys(&mut app, "S wait=5");
    assert!(app.world().resource::<Snowfall>().falling);
    assert_ne!(flakes(&mut app), still);
}

#[test]
fn z_and_x_move_the_camera_by_a_tenth_within_its_range_and_repeat_when_held() {
    let mut app = winter();
    keys(&mut app, "z z z");
    assert!((camera(&mut app).translation.y - 2.7).abs() < 1e-5);
    keys(&mut app, &"z ".repeat(40));
    assert!(
        (camera(&mut app).translation.y - 0.5).abs() < 1e-5,
        "stops at 0.5"
    );
    keys(&mut app, &"x ".repeat(120));
    assert!(
        (camera(&mut app).translation.y - 10.0).abs() < 1e-5,
        "stops at 10"
    );
    for key in ['z', 'x'] {
        let binding = WINTER_KEYS.iter().find(|b| b.key == Char(key)).unwrap();
        assert_eq!(binding.held, Held::Repeats, "{key}");
    }
    // The camera still looks at the snowman.
    let camera = camera(&mut app);
    let towards = (CAMERA_TARGET - camera.translation).normalize();
    assert!(camera.forward().as_vec3().dot(towards) > 0.99999);
}

#[test]
fn y_turns_the_camera_ten_degrees_about_the_snowman() {
    let mut app = winter();
    keys(&mut app, "y y y");
    let p = camera(&mut app).translation;
    // 30° about +y from (0, 3, 12): x = 12 sin 30°, z = 12 cos 30°.
    assert!(
        p.distance(Vec3::new(6.0, 3.0, 12.0 * 30f32.to_radians().cos())) < 1e-4,
        "{p}"
    );
    keys(&mut app, "Y Y Y Y");
    assert_eq!(state(&app).camera_turn_deg, 350.0);
    let p = camera(&mut app).translation;
    assert!((p.x + 12.0 * 10f32.to_radians().sin()).abs() < 1e-4, "{p}");
}

#[test]
fn d_turns_the_light_fifteen_degrees_about_y() {
    let mut app = winter();
    let start = direction(&mut app);
    keys(&mut app, "d d");
    let turned = direction(&mut app);
    assert!(
        (turned.y - start.y).abs() < 1e-6,
        "about y: its height stays"
    );
    // The turn from `start` about +y (right-hand rule), in degrees, −180…180.
    let turn = |v: Vec3| {
        let angle = |v: Vec3| (-v.z).atan2(v.x).to_degrees();
        (angle(v) - angle(start) + 540.0).rem_euclid(360.0) - 180.0
    };
    assert!((turn(turned) - 30.0).abs() < 1e-3, "{}", turn(turned));
    keys(&mut app, "D D D");
    assert!((turn(direction(&mut app)) + 15.0).abs() < 1e-3);
}

#[test]
fn c_cycles_the_light_colour_and_m_switches_it() {
    let mut app = winter();
    keys(&mut app, "c");
    assert_eq!(the_light(&mut app).0.color, Vec3::new(1.0, 1.0, 0.0));
    keys(&mut app, "C C");
    assert_eq!(the_light(&mut app).0.color, Vec3::new(1.0, 0.0, 1.0));
    keys(&mut app, "m");
    assert!(!the_light(&mut app).0.on);
    keys(&mut app, "M");
    assert!(the_light(&mut app).0.on);
}

#[test]
fn f_switches_the_filter_of_every_texture() {
    let mut app = winter();
    let textured = filters(&mut app);
    // Ground, three snowman spheres, six cubes and the background.
    assert_eq!(textured.len(), 11, "{textured:?}");
    assert!(textured.iter().all(|(_, f)| *f == TextureFilter::Linear));
    for (script, expected) in [
        ("f", TextureFilter::Mipmap),
        ("f", TextureFilter::Nearest),
        ("F", TextureFilter::Mipmap),
    ] {
        keys(&mut app, script);
        app.step();
        let now = filters(&mut app);
        assert_eq!(now.len(), 11);
        assert!(now.iter().all(|(_, f)| *f == expected), "{script}: {now:?}");
        assert_eq!(state(&app).filter, expected);
    }
}

#[test]
fn backspace_restores_the_start() {
    let mut app = winter();
    let light = the_light(&mut app).0;
    let start_camera = camera(&mut app);
    keys(&mut app, "z z y d c m f s wait=10");
    assert_ne!(the_light(&mut app).0, light);
    keys(&mut app, "Backspace");
    app.step();
    assert_eq!(the_light(&mut app).0, light);
    assert_eq!(camera(&mut app), start_camera);
    assert_eq!(state(&app), WinterState::default());
    assert!(
        filters(&mut app)
            .iter()
            .all(|(_, f)| *f == TextureFilter::Linear)
    );
    // Every flake is back where the scene placed it, moved on by the same few frames since
    // the press: the layout's place, fallen (and drifted) `frames` steps of 1/60 s.
    let layout = SNOWFALL.layout();
    let dt = FRAME_TIME.as_secs_f32();
    let moved = |(start, Flake { speed, drift }): (Transform, Flake), frames: u32| {
        let start = start.translation;
        let (mut y, mut x) = (start.y, start.x);
        for _ in 0..frames {
            y -= speed * dt;
            if y <= 0.0 {
                y = 8.0;
            }
            x = (x + drift * dt + 10.0).rem_euclid(20.0) - 10.0;
        }
        Vec3::new(x, y, start.z)
    };
    let now = flakes(&mut app);
    let frames = (0..=4).find(|&frames| {
        now.iter().all(|(flake, at, _)| {
            layout
                .iter()
                .find(|l| l.1 == *flake)
                .is_some_and(|l| moved(*l, frames).distance(*at) < 1e-3)
        })
    });
    assert!(
        frames.is_some(),
        "the flakes are not back at the layout's places"
    );
}

#[test]
fn the_state_report_has_the_labs_fields() {
    let mut app = winter();
    keys(&mut app, "d y wait=3");
    let report = snapshot(&mut app);
    assert_eq!(report["scene"], "winter");
    let winter = &report["winter"];
    assert_eq!(winter["snow"]["count"], 200);
    assert_eq!(winter["snow"]["falling"], true);
    let lowest = winter["snow"]["lowest_y"].as_f64().unwrap();
    let highest = winter["snow"]["highest_y"].as_f64().unwrap();
    assert!((0.0..highest).contains(&lowest) && highest <= 8.0);
    assert_eq!(winter["light"]["kind"], "directional");
    assert_eq!(winter["light"]["on"], true);
    assert_eq!(winter["light"]["color"], serde_json::json!([1.0, 1.0, 1.0]));
    // Lab 24's direction, normalized, turned 15° about y.
    let d = Quat::from_rotation_y(15f32.to_radians()) * Vec3::new(-12.0, -8.0, -0.1).normalize();
    let reported: Vec<f64> = serde_json::from_value(winter["light"]["direction"].clone()).unwrap();
    for (r, e) in reported.iter().zip([d.x, d.y, d.z]) {
        assert!((*r - f64::from(e)).abs() < 1e-5, "{reported:?}");
    }
    let cubes = winter["cubes"].as_array().unwrap();
    assert_eq!(cubes.len(), 6);
    for cube in cubes {
        let [low, high] = [0, 1].map(|i| cube["alpha"][i].as_f64().unwrap());
        assert!(0.3 <= low && low < high && high <= 0.8, "{cube}");
        assert!((cube["position"][1].as_f64().unwrap() - 0.4).abs() < 1e-6);
    }
    assert_eq!(winter["filter"], "linear");
    assert_eq!(winter["camera_turn_deg"], 10.0);
    assert_eq!(report["light"]["kind"], "directional");
}
