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

/// Moved to [`kit::formula_camera`], which [`prelude`](crate::prelude) has too.
#[deprecated(
    since = "0.1.0",
    note = "moved to phong_lab::scenes::kit::formula_camera (and phong_lab::prelude)"
)]
pub fn formula_camera() -> impl Bundle {
    kit::formula_camera()
}

/// Moved to [`kit::light`] (and `Sign` to [`kit::motion`]); the prelude has them.
#[deprecated(
    since = "0.1.0",
    note = "moved to phong_lab::scenes::kit::light (Sign: kit::motion); phong_lab::prelude has them"
)]
pub mod light_controls {
    pub use super::kit::light::*;
    pub use super::kit::motion::{Sign, motion_text};
}

/// Moved to [`kit::report`].
#[deprecated(since = "0.1.0", note = "moved to phong_lab::scenes::kit::report")]
pub mod report {
    pub use super::kit::motion::motion_json;
    pub use super::kit::report::*;
}

/// Moved to [`kit::status`].
#[deprecated(since = "0.1.0", note = "moved to phong_lab::scenes::kit::status")]
pub mod status {
    pub use super::kit::status::*;
}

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
