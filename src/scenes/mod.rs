//! The scenes: each is registered by name ([`SceneAppExt::add_scene`]) and shown by one Bevy
//! state, [`Scene`]; every entity a scene spawns carries `DespawnOnExit(its scene)`, so
//! leaving a scene leaves nothing behind.
//!
//! The built-in scenes (solar, crane, snow, probe, in `Tab` order) are plugins that use the
//! same public API as a scene of one's own: see `examples/my_scene.rs`.

pub mod crane;
#[cfg(test)]
mod fuzz_tests;
pub mod light_controls;
pub mod probe;
mod registry;
pub mod report;
pub mod snow;
pub mod solar;
pub mod status;
#[cfg(test)]
mod test_support;

use bevy::{
    core_pipeline::tonemapping::{DebandDither, Tonemapping},
    prelude::*,
    render::view::Msaa,
};

pub use registry::{
    Scene, SceneAppExt, SceneInfo, SceneRegistry, SceneReport, UnknownScene, open_scene,
};

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<status::StatusLines>();
    registry::plugin(app);
    light_controls::plugin(app);
    // The built-in scenes, in `Tab` order.
    app.add_plugins((solar::plugin, crane::plugin, snow::plugin, probe::plugin));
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
    use bevy::prelude::*;

    use super::{Scene, SceneRegistry, crane, probe, snow, solar, test_support::counts};
    use crate::{
        PhongLabPlugin,
        headless::{HeadlessApp, KeyStroke},
        input::keys::KeyName,
    };

    #[test]
    fn tab_cycles_the_scenes_and_leaves_nothing_behind() {
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin).insert_state(solar::SCENE);
        });
        app.step_frames(5);
        let start = counts(&mut app);
        let tab = KeyStroke::key(KeyName::Tab);
        let mut seen = Vec::new();
        for _ in 0..10 {
            app.tap(&tab);
            app.step_frames(3);
            seen.push(*app.world().resource::<State<Scene>>().get());
        }
        assert_eq!(
            &seen[..4],
            &[crane::SCENE, snow::SCENE, probe::SCENE, solar::SCENE]
        );
        // Ten switches through four scenes end two past the start; two more come back.
        assert_eq!(*seen.last().unwrap(), snow::SCENE);
        for _ in 0..2 {
            app.tap(&tab);
            app.step_frames(3);
        }
        assert_eq!(*app.world().resource::<State<Scene>>().get(), solar::SCENE);
        assert_eq!(
            counts(&mut app),
            start,
            "(entities, meshes, Phong materials, marker materials)"
        );
    }

    #[test]
    fn the_built_in_scenes_are_registered_in_tab_order() {
        let app = HeadlessApp::simulation(|app| {
            app.add_plugins(PhongLabPlugin);
        });
        let registry = app.world().resource::<SceneRegistry>();
        assert_eq!(registry.names(), ["solar", "crane", "snow", "probe"]);
        assert_eq!(registry.find("snow").unwrap(), snow::SCENE);
        let error = registry.find("moon").unwrap_err().to_string();
        assert_eq!(
            error,
            "unknown scene 'moon'; the scenes are solar, crane, snow, probe"
        );
        for info in registry.scenes() {
            assert!(!info.title.is_empty());
        }
    }
}
