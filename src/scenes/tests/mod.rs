//! The scenes' tests and what they share: a scene in a headless app that renders nothing, keys
//! through the keyboard path, the light, and the scene's `--state`. Each scene's own tests
//! (`crane.rs`, …) are that scene's `tests` module, so they see its private items.

mod fuzz;
mod scenes;

use bevy::{ecs::resource::IsResource, prelude::*};

use crate::scenes::{
    Scene,
    kit::{ReportedBody, light::LightRig, motion::Sign, report::scene_report},
};
use crate::{
    PhongLabPlugin,
    headless::HeadlessApp,
    input::script::parse_script,
    material::{LightMarkerMaterial, PhongLight, PhongMaterial},
};

/// `scene` after its first two frames, with exact 1/60 s frames.
pub fn scene_app(scene: Scene) -> HeadlessApp {
    let mut app = HeadlessApp::simulation(|app| {
        app.add_plugins(PhongLabPlugin).insert_state(scene);
    });
    app.step_frames(2);
    app
}

/// The transform of the one entity with `C` (the scene's camera, its root, …).
pub fn transform_of<C: Component>(app: &mut HeadlessApp) -> Transform {
    let world = app.world_mut();
    *world
        .query_filtered::<&Transform, With<C>>()
        .single(world)
        .unwrap()
}

/// The world position of the body `--state` lists as `name`.
pub fn world_position_of(app: &mut HeadlessApp, name: &str) -> Vec3 {
    let world = app.world_mut();
    world
        .query_filtered::<(&Name, &GlobalTransform), With<ReportedBody>>()
        .iter(world)
        .find(|(n, _)| n.as_str() == name)
        .map(|(_, t)| t.translation())
        .unwrap_or_else(|| panic!("no body {name}"))
}

/// Plays a key script.
pub fn keys(app: &mut HeadlessApp, script: &str) {
    app.run_script(&parse_script(script).unwrap());
}

/// The scene's one light, its rig and its world position.
pub fn the_light(app: &mut HeadlessApp) -> (PhongLight, LightRig, Vec3) {
    let world = app.world_mut();
    let (light, rig, transform) = world
        .query::<(&PhongLight, &LightRig, &GlobalTransform)>()
        .single(world)
        .unwrap();
    (light.clone(), rig.clone(), transform.translation())
}

/// The whole scene's state as `--state` reports it, frame number left out.
pub fn snapshot(app: &mut HeadlessApp) -> serde_json::Value {
    let mut report = scene_report(app.world_mut(), 0);
    report.as_object_mut().unwrap().remove("frame");
    report
}

/// Entities (resources, which are entities too, left out), meshes, Phong materials and marker
/// materials.
pub fn counts(app: &mut HeadlessApp) -> (usize, usize, usize, usize) {
    let world = app.world_mut();
    let entities = world
        .query_filtered::<Entity, Without<IsResource>>()
        .iter(world)
        .count();
    (
        entities,
        world.resource::<Assets<Mesh>>().len(),
        world.resource::<Assets<PhongMaterial>>().len(),
        world.resource::<Assets<LightMarkerMaterial>>().len(),
    )
}

/// The Phong materials of the entities that have a `C`, in the query's order.
pub fn materials_of<C: Component>(app: &mut HeadlessApp) -> Vec<PhongMaterial> {
    let world = app.world_mut();
    let handles: Vec<Handle<PhongMaterial>> = world
        .query_filtered::<&MeshMaterial3d<PhongMaterial>, With<C>>()
        .iter(world)
        .map(|m| m.0.clone())
        .collect();
    let materials = world.resource::<Assets<PhongMaterial>>();
    handles
        .iter()
        .map(|handle| materials.get(handle).unwrap().clone())
        .collect()
}

/// Which way the scene's camera orbits (`a` / `A`), or `None`.
pub fn camera_orbit(app: &mut HeadlessApp) -> Option<Sign> {
    let world = app.world_mut();
    world
        .query::<&super::kit::CameraOrbit>()
        .single(world)
        .unwrap()
        .turning
}
