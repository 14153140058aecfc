//! The course's Phong formula as a Bevy [`Material`]: [`PhongMaterial`] for lit objects,
//! [`PhongLight`] entities for the lights, and an unlit marker drawn at each light.
//!
//! The WGSL lives in `shaders/` at the top of the repository and is embedded in the binary, so
//! the app finds it from any working directory; run from the source tree, edits to it reload.

mod lights;
mod marker;
mod phong;
mod pipelines;
pub mod render_scale;
mod settings;
pub mod shader_guard;
pub mod shaders;
pub mod student;
mod unlit;
pub(crate) mod warmup;

use bevy::{
    camera::{CompositingSpace, RenderTarget},
    prelude::*,
};

pub use lights::PhongLight;
pub(crate) use lights::{LightSlot, PHONG_LIGHTS_BUFFER};
#[cfg(test)]
pub(crate) use marker::MarkerEntity;
pub use marker::{LIGHT_OFF_MARKER_COLOR, LightMarker, LightMarkerMaterial};
pub use phong::{PhongMaterial, PhongMaterialKey};
pub(crate) use pipelines::pipeline_errors;
pub use render_scale::{AutoRenderScale, RenderScale};
pub use settings::{LightingSettings, ShadingMode};
pub use shaders::PhongShaders;
pub(crate) use unlit::UnlitMaterial;

/// A query filter for the scene's own lit objects: every entity but the invisible ones the
/// window keeps to have each shading mode's pipeline compiled in advance. A system that reads
/// or edits the scene's materials (as the panel and the inspector do) queries with it:
/// `Query<&MeshMaterial3d<PhongMaterial>, SceneObject>`.
pub type SceneObject = Without<warmup::PipelineWarmup>;

/// The most lights the shader sums over; lights beyond it are ignored with a warning.
pub const MAX_PHONG_LIGHTS: u32 = 8;

/// Adds the materials, the light buffer and the shaders.
pub(crate) fn plugin(app: &mut App) {
    shaders::plugin(app);
    app.add_plugins((
        MaterialPlugin::<PhongMaterial>::default(),
        MaterialPlugin::<LightMarkerMaterial>::default(),
    ));
    lights::plugin(app);
    marker::plugin(app);
    render_scale::plugin(app);
    shader_guard::plugin(app);
    app.init_resource::<LightingSettings>()
        .init_resource::<student::LoadedSceneFormula>()
        // Before the asset events go out: the new pipelines are asked for this frame.
        .add_systems(
            PostUpdate,
            phong::apply_shading_mode.before(bevy::asset::AssetEventSystems),
        );
}

/// In the window, cameras that draw to it blend in display space (see
/// [`composite_in_display_space`]).
pub(crate) fn window_plugin(app: &mut App) {
    app.add_observer(composite_in_display_space);
}

/// A camera drawing to the window gets `CompositingSpace::Srgb`: its main texture then holds
/// the bytes the window shows (`Rgba8Unorm`), so a translucent pixel is `α·value + (1 − α)·behind`
/// on those bytes, as in an offscreen render, instead of a blend of their sRGB decodings.
fn composite_in_display_space(
    add: On<Add, Camera3d>,
    cameras: Query<&RenderTarget>,
    mut commands: Commands,
) {
    if draws_to_window(cameras.get(add.entity).ok()) {
        commands
            .entity(add.entity)
            .insert_if_new(CompositingSpace::Srgb);
    }
}

/// Whether a camera with this target (none: Bevy's default) draws to the window.
pub(crate) fn draws_to_window(target: Option<&RenderTarget>) -> bool {
    matches!(target, Some(RenderTarget::Window(_)) | None)
}

#[cfg(test)]
mod tests {
    use bevy::{prelude::*, render::storage::ShaderBuffer};

    use super::PhongMaterial;
    use crate::{PhongLabPlugin, headless::HeadlessApp, scenes::SceneRegistry};

    #[derive(Resource, Default)]
    struct Changes {
        materials: usize,
        buffers: usize,
    }

    fn count_changes(
        mut materials: MessageReader<AssetEvent<PhongMaterial>>,
        mut buffers: MessageReader<AssetEvent<ShaderBuffer>>,
        mut changes: ResMut<Changes>,
    ) {
        // Added, modified or removed: anything but the load notice of an unchanged asset.
        changes.materials += materials
            .read()
            .filter(|e| !matches!(e, AssetEvent::LoadedWithDependencies { .. }))
            .count();
        changes.buffers += buffers
            .read()
            .filter(|e| !matches!(e, AssetEvent::LoadedWithDependencies { .. }))
            .count();
    }

    /// Every material's light loop runs over the scene's lights, whatever the scene and however
    /// many lights come and go: one light, one step.
    #[test]
    fn the_light_loop_follows_the_scenes_light_count() {
        let counts = |app: &mut HeadlessApp| -> Vec<u32> {
            let materials = app.world().resource::<Assets<PhongMaterial>>();
            let mut counts: Vec<u32> = materials.iter().map(|(_, m)| m.light_count).collect();
            counts.sort_unstable();
            counts.dedup();
            counts
        };
        for (name, lights) in [("solar", 1), ("crane", 2), ("winter", 1)] {
            let mut app = HeadlessApp::simulation(|app| {
                app.add_plugins(PhongLabPlugin);
                crate::scenes::open_scene(app, name).unwrap();
            });
            app.step_frames(2);
            assert_eq!(counts(&mut app), [lights], "{name}");
            let extra = app.world_mut().spawn(super::PhongLight::default()).id();
            app.step();
            assert_eq!(counts(&mut app), [lights + 1], "{name} with one more light");
            app.world_mut().despawn(extra);
            app.step();
            assert_eq!(counts(&mut app), [lights], "{name} with it gone");
        }
    }

    /// Once a scene stands still, a frame touches no Phong material and not the light buffer:
    /// nothing is re-prepared or re-uploaded while nothing changes.
    #[test]
    fn an_idle_frame_mutates_no_material_and_no_light_buffer() {
        let names: Vec<&str> = {
            let app = HeadlessApp::simulation(|app| {
                app.add_plugins(PhongLabPlugin);
            });
            app.world().resource::<SceneRegistry>().names()
        };
        // The snow falls and the solar scene's light stands still; every scene starts idle as
        // far as its materials and lights go.
        for name in names {
            let mut app = HeadlessApp::simulation(|app| {
                app.add_plugins(PhongLabPlugin)
                    .init_resource::<Changes>()
                    .add_systems(Last, count_changes);
                crate::scenes::open_scene(app, name).unwrap();
            });
            app.step_frames(5);
            *app.world_mut().resource_mut::<Changes>() = Changes::default();
            app.step_frames(30);
            let changes = app.world().resource::<Changes>();
            assert_eq!(
                (changes.materials, changes.buffers),
                (0, 0),
                "{name}: (Phong material events, light buffer events) in 30 idle frames"
            );
        }
    }
}
