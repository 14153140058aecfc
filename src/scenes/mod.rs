//! The scenes: each is registered by name ([`SceneAppExt::add_scene`]) and shown by one Bevy
//! state, [`Scene`]; every entity a scene spawns carries `DespawnOnExit(its scene)`, so
//! leaving a scene leaves nothing behind.
//!
//! The built-in scenes (solar, crane, snow, texture, winter, probe, in `Tab` order) are plugins that use the
//! same public API as a scene of one's own: see `examples/my_scene.rs`.

pub mod crane;
pub mod kit;
pub mod probe;
mod registry;
pub mod snow;
pub mod solar;
pub(crate) mod stress;
#[cfg(test)]
pub(crate) mod tests;
pub mod texture_lab;
pub mod winter;

use bevy::prelude::*;

pub use registry::{
    Scene, SceneAppExt, SceneInfo, SceneRegistry, SceneReport, UnknownScene, open_scene,
};

/// The scene the app opens on unless told otherwise (`--scene`, `open_scene`): the first of
/// the `Tab` order.
pub const OPENING_SCENE: Scene = solar::SCENE;

pub(super) fn plugin(app: &mut App) {
    registry::plugin(app);
    kit::plugin(app);
    // The built-in scenes, in `Tab` order.
    app.add_plugins((
        solar::plugin,
        crane::plugin,
        snow::plugin,
        texture_lab::plugin,
        winter::plugin,
        probe::plugin,
    ))
    .insert_state(OPENING_SCENE);
}
