//! A scene's `Backspace`, written once: the scene sends [`ResetScene`], and every entity that
//! knows its start goes back to it in the same frame — a [`Start`]'s transform, the light to
//! its [`LightStart`], the snowflakes to their places, and every camera
//! orbit stopped. The scene resets its own resources (its motions, its state) beside it.
//!
//! The lighting lab's edits are not a scene's start: a reset leaves the material edits and the
//! lighting switches as they are (the panel's Reset brings those back), and the light's colour,
//! intensity and kind come back with the light.

use bevy::prelude::*;

use super::{CameraOrbit, LightRig, LightStart};
use crate::{AppSet, material::PhongLight};

/// Where an entity starts: [`ResetScene`] puts its transform back to this. Spawn it with
/// [`Start::at`], which places the entity there too.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Start(pub Transform);

impl Start {
    /// The entity at `transform`, remembering it as its start.
    pub fn at(transform: Transform) -> (Start, Transform) {
        (Start(transform), transform)
    }
}

/// Puts the scene back to its start (see the module's documentation); a scene's reset key
/// writes it. It takes effect after the frame's other keys, before anything moves.
#[derive(Message, Clone, Copy, Debug, Default)]
pub struct ResetScene;

pub(super) fn plugin(app: &mut App) {
    app.add_message::<ResetScene>()
        .add_systems(Update, reset_to_start.in_set(AppSet::Reset));
}

fn reset_to_start(
    mut resets: MessageReader<ResetScene>,
    mut starts: Query<(&Start, &mut Transform), Without<LightStart>>,
    mut lights: Query<(&LightStart, &mut PhongLight, &mut LightRig, &mut Transform)>,
    mut orbits: Query<&mut CameraOrbit>,
) {
    if resets.read().count() == 0 {
        return;
    }
    for (start, mut transform) in &mut starts {
        *transform = start.0;
    }
    for (start, mut light, mut rig, mut transform) in &mut lights {
        start.restore(&mut light, &mut rig, &mut transform);
    }
    for mut orbit in &mut orbits {
        orbit.turning = None;
    }
}
