//! The scenes, one Bevy state each; every entity a scene spawns carries
//! `DespawnOnExit(its state)`, so leaving a scene leaves nothing behind.

pub mod crane;
pub mod light_rig;
pub mod probe;
pub mod report;
pub mod solar;
pub mod status;

use bevy::{
    core_pipeline::tonemapping::{DebandDither, Tonemapping},
    prelude::*,
    render::view::Msaa,
};

/// Which scene is shown.
#[derive(States, Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Scene {
    /// Labs 15 + 20: the sun, planets and moons.
    #[default]
    Solar,
    /// Labs 17 + 21: the crane on a floor.
    Crane,
    /// One sphere and one light: the formula on its own, for checks and references.
    Probe,
}

impl Scene {
    /// In the order `Tab` cycles through them.
    pub const ALL: [Scene; 3] = [Scene::Solar, Scene::Crane, Scene::Probe];

    /// The name used on the command line (`--scene NAME`).
    pub fn name(self) -> &'static str {
        match self {
            Scene::Solar => "solar",
            Scene::Crane => "crane",
            Scene::Probe => "probe",
        }
    }

    /// The scene's title, for people.
    pub fn title(self) -> &'static str {
        match self {
            Scene::Solar => "Sun, planets and moons (labs 15 + 20)",
            Scene::Crane => "The crane (labs 17 + 21)",
            Scene::Probe => "Probe: one sphere, one light",
        }
    }

    /// The scene `Tab` switches to.
    pub fn next(self) -> Scene {
        let index = Self::ALL.iter().position(|s| *s == self).unwrap_or(0);
        Self::ALL[(index + 1) % Self::ALL.len()]
    }

    pub fn from_name(name: &str) -> Option<Scene> {
        Self::ALL.into_iter().find(|scene| scene.name() == name)
    }
}

pub(super) fn plugin(app: &mut App) {
    app.init_state::<Scene>()
        .init_resource::<report::SceneReports>();
    light_rig::plugin(app);
    status::plugin(app);
    probe::plugin(app);
    solar::plugin(app);
    crane::plugin(app);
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

#[cfg(test)]
mod tests {
    use bevy::{ecs::resource::IsResource, prelude::*};

    use super::Scene;
    use crate::{
        PhongLabPlugin,
        headless::{HeadlessApp, KeyStroke},
        material::{LightMarkerMaterial, PhongMaterial},
    };

    /// Entities (resources, which are entities too, left out) and assets.
    fn counts(app: &mut HeadlessApp) -> (usize, usize, usize, usize) {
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

    #[test]
    fn tab_cycles_the_scenes_and_leaves_nothing_behind() {
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin).insert_state(Scene::Solar);
        });
        app.step_frames(5);
        let start = counts(&mut app);
        let tab = KeyStroke::named(KeyCode::Tab, bevy::input::keyboard::Key::Tab);
        let mut seen = Vec::new();
        for _ in 0..10 {
            app.tap(&tab);
            app.step_frames(3);
            seen.push(*app.world().resource::<State<Scene>>().get());
        }
        assert_eq!(&seen[..3], &[Scene::Crane, Scene::Probe, Scene::Solar]);
        // Ten switches through three scenes end one past the start; two more come back.
        assert_eq!(*seen.last().unwrap(), Scene::Crane);
        for _ in 0..2 {
            app.tap(&tab);
            app.step_frames(3);
        }
        assert_eq!(*app.world().resource::<State<Scene>>().get(), Scene::Solar);
        assert_eq!(
            counts(&mut app),
            start,
            "(entities, meshes, Phong materials, marker materials)"
        );
    }
}
