//! 100,000 seeded random key events over every scene, scene switches and the lab's keys, in a
//! headless app that renders nothing, with the scenes' invariants checked after every frame.
//! A failure names the seed and writes the `--keys` script that replays it.
//!
//!     PHONG_LAB_FUZZ_SEED=7 cargo test --release --lib fuzz

use bevy::{
    ecs::schedule::SingleThreadedExecutor, platform::collections::HashMap, prelude::*,
    render::sync_world::SyncToRenderWorld,
};

use super::counts;
use crate::scenes::{
    Scene, crane,
    kit::light::{LightRig, RevolutionCentre, light_keys},
    snow, solar, texture_lab, winter,
};
use crate::{
    PhongLabPlugin,
    headless::HeadlessApp,
    input::{keymap::Binding, keys::KeyName},
    material::{PhongLight, PhongMaterial},
    seeded::SeededRandom,
};

const EVENTS: usize = 100_000;

fn names<A>(keys: &[Binding<A>]) -> Vec<KeyName> {
    keys.iter().map(|binding| binding.key).collect()
}

/// Every key the scenes and the lab know, but for quitting.
fn key_pool() -> Vec<KeyName> {
    let mut pool = Vec::new();
    pool.extend(names(&light_keys(snow::LIGHT_KEYS)));
    pool.extend(names(solar::SOLAR_KEYS));
    pool.extend(names(crane::CRANE_KEYS));
    pool.extend(names(snow::SNOW_KEYS));
    pool.extend(names(texture_lab::TEXTURE_LAB_KEYS));
    pool.extend(names(winter::WINTER_KEYS));
    pool.extend([KeyName::F(1), KeyName::F(3), KeyName::F(4)]);
    pool.sort_by_key(|key| key.token());
    pool.dedup();
    pool
}

fn finite(v: Vec3) -> bool {
    v.is_finite()
}

/// What must hold after every frame; `Err` says what did not.
fn check(app: &mut HeadlessApp, entry_radius: Option<f32>) -> Result<(), String> {
    let world = app.world_mut();
    for (entity, transform) in world.query::<(Entity, &Transform)>().iter(world) {
        if !(finite(transform.translation)
            && transform.rotation.is_finite()
            && finite(transform.scale))
        {
            return Err(format!("{entity}: {transform:?}"));
        }
    }
    for light in world.query::<&PhongLight>().iter(world) {
        if !(finite(light.color) && light.intensity.is_finite()) {
            return Err(format!("light: {light:?}"));
        }
    }
    for (_, material) in world.resource::<Assets<PhongMaterial>>().iter() {
        let c = material.coefficients();
        if !(finite(c.color)
            && [c.ka, c.kd, c.ks, c.shininess]
                .iter()
                .all(|v| v.is_finite()))
        {
            return Err(format!("material: {c:?}"));
        }
    }
    let scene = *world.resource::<State<Scene>>().get();
    if scene == crane::SCENE {
        let arm = world.resource::<crane::ArmAngle>().0;
        if arm.abs() > crane::ARM_LIMIT_DEG + 1e-3 {
            return Err(format!("arm angle {arm}"));
        }
        for transform in world
            .query_filtered::<&Transform, With<crane::LowerBody>>()
            .iter(world)
        {
            let p = transform.translation;
            let on_floor = (p.y - crane::LOWER_BODY_SIZE.y / 2.0).abs() < 1e-4;
            if !on_floor || p.x.abs() > crane::lower_body_limit() + 1e-4 {
                return Err(format!("the crane left the floor: {p}"));
            }
        }
    }
    if scene == winter::SCENE {
        let height = world.resource::<winter::WinterState>().camera_height;
        let (low, high) = winter::CAMERA_HEIGHT_RANGE;
        if !(low - 1e-4..=high + 1e-4).contains(&height) {
            return Err(format!("winter camera height {height}"));
        }
        for transform in world
            .query_filtered::<&Transform, With<crate::scenes::kit::Flake>>()
            .iter(world)
        {
            let p = transform.translation;
            let half = winter::GROUND_HALF_SIZE + 1e-3;
            if !(-1e-3..=winter::SNOWFALL.top + 1e-3).contains(&p.y) || p.x.abs() > half {
                return Err(format!("a winter flake left the scene: {p}"));
            }
        }
    }
    for (rig, transform) in world.query::<(&LightRig, &Transform)>().iter(world) {
        // The sun moves: its light's distance to it changes with the keys.
        let Some(radius) = radius_about_fixed_axis(rig, transform) else {
            continue;
        };
        if scene == snow::SCENE {
            let (low, high) = snow::LIGHT_ORBIT_RADIUS_RANGE;
            if !(low - 1e-3..=high + 1e-3).contains(&radius) || transform.translation.z.abs() > 1e-3
            {
                return Err(format!(
                    "the snow light left its circle: {}",
                    transform.translation
                ));
            }
        } else if let Some(expected) = entry_radius
            && (radius - expected).abs() > 1e-3 * expected.max(1.0)
        {
            return Err(format!("light radius {radius}, on its orbit {expected}"));
        }
    }
    Ok(())
}

/// A light's distance to the axis it revolves about, when that axis is fixed.
fn radius_about_fixed_axis(rig: &LightRig, transform: &Transform) -> Option<f32> {
    let RevolutionCentre::Point(centre) = rig.centre else {
        return None;
    };
    let offset = transform.translation - centre;
    Some((offset - offset.dot(rig.axis) * rig.axis).length())
}

fn light_radius(app: &mut HeadlessApp) -> Option<f32> {
    let world = app.world_mut();
    world
        .query::<(&LightRig, &Transform)>()
        .iter(world)
        .find_map(|(rig, transform)| radius_about_fixed_axis(rig, transform))
}

#[test]
fn random_keys_over_every_scene_keep_every_invariant() {
    let seed = std::env::var("PHONG_LAB_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_261_213u64);
    let mut random = SeededRandom::new(seed);
    let pool = key_pool();
    let mut app = HeadlessApp::simulation(|app| {
        app.add_plugins(PhongLabPlugin).insert_state(solar::SCENE);
    });
    // One thread: a frame of this small world is shorter than waking the task pool's threads.
    for (_, schedule) in app.world_mut().resource_mut::<Schedules>().iter_mut() {
        schedule.set_executor(SingleThreadedExecutor::new());
    }
    let mut script: Vec<String> = Vec::new();
    let mut scene_counts: HashMap<Scene, (usize, usize, usize, usize)> = HashMap::new();
    let mut entry_radius = None;
    let mut since_switch = 0u32;
    for event in 0..EVENTS {
        // About one event in a hundred switches scene.
        let key = if random.unit() < 0.01 {
            KeyName::Tab
        } else {
            pool[(random.unit() * pool.len() as f32) as usize % pool.len()]
        };
        script.push(key.token());
        app.press_for_one_frame(&key.stroke().expect("a key of the table"));
        since_switch = if key == KeyName::Tab {
            0
        } else {
            since_switch + 1
        };
        // Two frames after a switch the new scene is in place (and its markers spawned).
        if since_switch == 2 {
            let scene = *app.world().resource::<State<Scene>>().get();
            let now = counts(&mut app);
            let first = *scene_counts.entry(scene).or_insert(now);
            entry_radius = light_radius(&mut app);
            if now != first {
                fail(
                    seed,
                    &script,
                    &format!("{} came back as {now:?}, first {first:?}", scene.name()),
                );
            }
        }
        let radius = if since_switch >= 2 {
            entry_radius
        } else {
            None
        };
        if let Err(what) = check(&mut app, radius) {
            fail(seed, &script, &format!("after event {event}: {what}"));
        }
    }
    assert!(
        scene_counts.len() >= 3,
        "the run visited {:?}",
        scene_counts.keys()
    );
}

/// Writes the replay script and fails with the seed.
fn fail(seed: u64, script: &[String], what: &str) -> ! {
    let path = std::env::temp_dir().join(format!("phong-lab-fuzz-{seed}.keys"));
    let _ = std::fs::write(&path, script.join(" "));
    panic!(
        "fuzz seed {seed}: {what}\nreplay: phong-lab render --scene solar --width 64 --height 48 \
         --out replay.png --keys \"$(cat {})\"",
        path.display()
    );
}

/// 20,000 frames (over five minutes at 60 fps) of periodic key activity and scene switches:
/// every scene comes back with the entity and asset counts it had the first time.
#[test]
fn a_long_run_keeps_every_scenes_counts() {
    let mut app = HeadlessApp::simulation(|app| {
        app.add_plugins(PhongLabPlugin).insert_state(solar::SCENE);
    });
    for (_, schedule) in app.world_mut().resource_mut::<Schedules>().iter_mut() {
        schedule.set_executor(SingleThreadedExecutor::new());
    }
    let activity = ["c", "r", "Space", "b", "t", "a", "f", "F3", "m", "y"];
    let mut first: HashMap<Scene, (usize, usize, usize, usize)> = HashMap::new();
    let mut checked = 0;
    let mut frame = 0u32;
    while frame < 20_000 {
        for token in activity {
            let key = KeyName::from_token(token).unwrap().stroke().unwrap();
            app.press_for_one_frame(&key);
            app.step_frames(39);
            frame += 40;
        }
        let scene = *app.world().resource::<State<Scene>>().get();
        let now = counts(&mut app);
        let was = *first.entry(scene).or_insert(now);
        assert_eq!(now, was, "{} after {frame} frames", scene.name());
        // The render world mirrors exactly the synced entities: the sync records of every
        // spawn and despawn are taken each frame, not left to pile up.
        let synced = app
            .world_mut()
            .query_filtered::<(), With<SyncToRenderWorld>>()
            .iter(app.world())
            .count();
        assert!(synced > 0, "{} has synced entities", scene.name());
        assert_eq!(
            app.render_world_entities(),
            synced,
            "{} after {frame} frames: render world against synced entities",
            scene.name()
        );
        checked += 1;
        app.press_for_one_frame(&KeyName::Tab.stroke().unwrap());
        app.step_frames(3);
        frame += 4;
    }
    assert_eq!(first.len(), 6, "every scene visited");
    assert!(checked >= 40, "{checked} checks");
}
