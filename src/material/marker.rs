//! The small unlit object drawn at a light's position, in the light's colour.

use bevy::{
    mesh::MeshVertexBufferLayoutRef,
    pbr::{MaterialPipeline, MaterialPipelineKey},
    prelude::*,
    render::{
        render_resource::{AsBindGroup, RenderPipelineDescriptor, SpecializedMeshPipelineError},
        storage::ShaderBuffer,
    },
    shader::ShaderRef,
};

use super::{LightSlot, MARKER_SHADER_PATH, PHONG_LIGHTS_BUFFER, shader_defs};

/// What a marker shows while its light is off (mirrors `OFF_COLOR` in `light_marker.wgsl`).
pub const LIGHT_OFF_MARKER_COLOR: Vec3 = Vec3::splat(0.25);

/// Put on a [`PhongLight`](super::PhongLight) entity to draw a small sphere at the light. The
/// marker reads the light's colour and state from the light buffer, so it follows every change
/// without its material being touched.
#[derive(Component, Clone, Copy, Debug)]
pub struct LightMarker {
    /// The marker sphere's radius.
    pub radius: f32,
}

impl Default for LightMarker {
    fn default() -> Self {
        Self { radius: 0.12 }
    }
}

/// The marker's material: which slot of the light buffer to show.
#[derive(Asset, TypePath, AsBindGroup, Debug, Clone)]
pub struct LightMarkerMaterial {
    /// The light's slot in the light buffer.
    #[uniform(0)]
    pub light_slot: u32,
    /// The shared light buffer.
    #[storage(1, read_only)]
    pub lights: Handle<ShaderBuffer>,
}

impl Material for LightMarkerMaterial {
    fn fragment_shader() -> ShaderRef {
        MARKER_SHADER_PATH.into()
    }

    fn enable_prepass() -> bool {
        false
    }

    fn enable_shadows() -> bool {
        false
    }

    fn specialize(
        _pipeline: &MaterialPipeline,
        descriptor: &mut RenderPipelineDescriptor,
        _layout: &MeshVertexBufferLayoutRef,
        key: MaterialPipelineKey<Self>,
    ) -> Result<(), SpecializedMeshPipelineError> {
        if let Some(fragment) = descriptor.fragment.as_mut() {
            fragment
                .shader_defs
                .extend(shader_defs(key.mesh_key.target_format()));
        }
        Ok(())
    }
}

/// The marker entity spawned for a light (a child of it). The app only asks whether a light
/// has one; the tests follow it to the marker.
#[derive(Component)]
pub(crate) struct MarkerEntity(#[cfg_attr(not(test), allow(dead_code))] pub Entity);

pub(super) fn plugin(app: &mut App) {
    app.add_systems(PostUpdate, spawn_markers);
}

fn spawn_markers(
    lights: Query<(Entity, &LightMarker, &LightSlot), Without<MarkerEntity>>,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<LightMarkerMaterial>>,
    mut commands: Commands,
) {
    for (light, marker, slot) in &lights {
        let mesh = meshes.add(Sphere::new(marker.radius).mesh().uv(16, 8));
        let material = materials.add(LightMarkerMaterial {
            light_slot: slot.0,
            lights: PHONG_LIGHTS_BUFFER,
        });
        let child = commands
            .spawn((
                Name::new("light marker"),
                Mesh3d(mesh),
                MeshMaterial3d(material),
                ChildOf(light),
            ))
            .id();
        commands.entity(light).insert(MarkerEntity(child));
    }
}
