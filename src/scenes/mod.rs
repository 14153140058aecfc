//! The scenes, one Bevy state each; every entity a scene spawns carries
//! `DespawnOnExit(its state)`, so leaving a scene leaves nothing behind.

pub mod probe;

use bevy::{
    core_pipeline::tonemapping::{DebandDither, Tonemapping},
    prelude::*,
    render::view::Msaa,
};

/// Which scene is shown.
#[derive(States, Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Scene {
    /// One sphere and one light: the formula on its own, for checks and references.
    #[default]
    Probe,
}

impl Scene {
    pub const ALL: [Scene; 1] = [Scene::Probe];

    /// The name used on the command line (`--scene NAME`).
    pub fn name(self) -> &'static str {
        match self {
            Scene::Probe => "probe",
        }
    }

    pub fn from_name(name: &str) -> Option<Scene> {
        Self::ALL.into_iter().find(|scene| scene.name() == name)
    }
}

pub(super) fn plugin(app: &mut App) {
    app.init_state::<Scene>();
    probe::plugin(app);
}

/// A camera that shows the formula's value unchanged: no tone mapping, no dithering and no
/// MSAA (which would blend edge pixels with the background).
pub fn formula_camera() -> impl Bundle {
    (
        Camera3d::default(),
        Tonemapping::None,
        DebandDither::Disabled,
        Msaa::Off,
    )
}
