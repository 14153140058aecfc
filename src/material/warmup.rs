//! In the window, every shading mode's pipelines (the side-by-side one and the wireframe ones
//! too) are compiled in the background from the start, so that `F3`, `F5` and `M` switch at
//! once instead of blanking the objects while a pipeline compiles. Each camera carries a few
//! invisible entities — a sphere scaled to nothing, one per mode — that ask for those
//! pipelines. Headless apps compile pipelines as they are needed and do without.

use bevy::{platform::collections::HashSet, prelude::*};

use super::{PhongMaterial, ShadingMode, shader_guard::SharedPipelineReport};

/// One of the invisible entities that keep a pipeline compiled; the lab and the interface
/// leave them out of what they show and edit.
#[derive(Component, Debug, Clone, Copy)]
pub struct PipelineWarmup;

/// The warm-up mesh and materials: one material per shading mode, solid and wireframe, whose
/// mode stays as it is whatever [`LightingSettings`](super::LightingSettings) says.
#[derive(Resource, Default)]
pub(crate) struct WarmupMaterials {
    mesh: Option<Handle<Mesh>>,
    materials: Vec<Handle<PhongMaterial>>,
    ids: HashSet<AssetId<PhongMaterial>>,
}

impl WarmupMaterials {
    /// Whether this material is a warm-up one.
    pub fn contains(&self, id: AssetId<PhongMaterial>) -> bool {
        self.ids.contains(&id)
    }
}

/// Adds the warm-up to an app (the window does).
pub(crate) fn plugin(app: &mut App) {
    app.init_resource::<WarmupMaterials>()
        .add_observer(warm_up_for_camera)
        .add_systems(PostUpdate, hide_when_compiled);
}

/// Frames with no pipeline compiling, and no new warm-up entity, after which the warm-up
/// entities are hidden: their pipelines stay compiled in the cache, and drawing them every
/// frame is work no one sees.
const SETTLED_FRAMES: u32 = 10;

fn hide_when_compiled(
    report: Option<Res<SharedPipelineReport>>,
    added: Query<(), Added<PipelineWarmup>>,
    mut settled: Local<u32>,
    mut warmups: Query<&mut Visibility, With<PipelineWarmup>>,
) {
    let waiting = report.is_some_and(|report| report.get().waiting > 0);
    if waiting || !added.is_empty() {
        *settled = 0;
        return;
    }
    *settled = settled.saturating_add(1);
    if *settled >= SETTLED_FRAMES {
        for mut visibility in &mut warmups {
            visibility.set_if_neq(Visibility::Hidden);
        }
    }
}

fn warm_up_for_camera(
    add: On<Add, Camera3d>,
    mut warmup: ResMut<WarmupMaterials>,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<PhongMaterial>>,
    mut commands: Commands,
) {
    if warmup.mesh.is_none() {
        // The scenes' meshes (Bevy's spheres and cuboids) have the same vertex layout.
        warmup.mesh = Some(meshes.add(Sphere::new(1.0).mesh().uv(4, 2)));
        // Each mode alone, and the three side by side (`F5`), solid and wireframe.
        let modes = ShadingMode::ALL.map(|shading| (shading, false));
        for wireframe in [false, true] {
            for (shading, compare) in modes.into_iter().chain([(ShadingMode::Phong, true)]) {
                let handle = materials.add(PhongMaterial {
                    wireframe,
                    shading,
                    compare,
                    ..default()
                });
                warmup.ids.insert(handle.id());
                warmup.materials.push(handle);
            }
        }
    }
    let Some(mesh) = warmup.mesh.clone() else {
        return;
    };
    for material in &warmup.materials {
        // In front of the camera, so it is in view, and too small to cover a pixel.
        commands.spawn((
            Name::new("pipeline warm-up"),
            PipelineWarmup,
            Mesh3d(mesh.clone()),
            MeshMaterial3d(material.clone()),
            Transform::from_xyz(0.0, 0.0, -1.0).with_scale(Vec3::splat(1e-6)),
            ChildOf(add.entity),
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{
        PhongLabPlugin,
        headless::{HeadlessApp, KeyStroke},
        input::keys::KeyName,
        scenes::solar,
    };

    /// How many warm-up entities there are, and how many of them are not hidden.
    fn shown(app: &mut HeadlessApp) -> (usize, usize) {
        let world = app.world_mut();
        let all: Vec<Visibility> = world
            .query_filtered::<&Visibility, With<PipelineWarmup>>()
            .iter(world)
            .copied()
            .collect();
        let shown = all.iter().filter(|v| **v != Visibility::Hidden).count();
        (all.len(), shown)
    }

    /// Once nothing compiles, the warm-up entities stop being drawn; a new camera's are drawn
    /// until they have settled too.
    #[test]
    fn warm_up_entities_are_hidden_once_their_pipelines_settle() {
        let mut app = HeadlessApp::simulation(|app| {
            app.add_plugins((PhongLabPlugin, plugin))
                .insert_state(solar::SCENE);
        });
        app.step_frames(2);
        let (count, shown_at_start) = shown(&mut app);
        assert!(
            count > 0 && shown_at_start == count,
            "{count}, {shown_at_start}"
        );
        // While pipelines are still compiling, they stay drawn, however long that takes.
        let report = super::super::shader_guard::SharedPipelineReport::default();
        app.world_mut().insert_resource(report.clone());
        let compiling = |waiting| super::super::shader_guard::PipelineReport {
            waiting,
            ..Default::default()
        };
        report.set(compiling(3));
        app.step_frames(3 * SETTLED_FRAMES);
        assert_eq!(shown(&mut app), (count, count), "still compiling");
        report.set(compiling(0));
        app.step_frames(SETTLED_FRAMES - 1);
        assert_eq!(shown(&mut app).1, count, "not settled yet");
        app.step_frames(2);
        assert_eq!(shown(&mut app).1, 0);
        app.tap(&KeyStroke::key(KeyName::Tab));
        app.step();
        let (count, shown_now) = shown(&mut app);
        assert!(
            count > 0 && shown_now == count,
            "the next scene's camera: {shown_now} of {count}"
        );
        app.step_frames(SETTLED_FRAMES + 1);
        assert_eq!(shown(&mut app).1, 0);
    }
}
