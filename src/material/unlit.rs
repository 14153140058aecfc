//! The bench's floor: the mesh path every material takes and nothing else (see
//! `shaders/unlit.wgsl`), the position only and one constant colour.

use bevy::{
    mesh::MeshVertexBufferLayoutRef,
    pbr::{MaterialPipeline, MaterialPipelineKey},
    prelude::*,
    render::render_resource::{
        AsBindGroup, RenderPipelineDescriptor, SpecializedMeshPipelineError,
    },
    shader::ShaderRef,
};

use super::shaders::{UNLIT, no_prepass_and_no_shadows};

/// A material that does no work: what drawing a mesh costs with no formula.
#[derive(Asset, TypePath, AsBindGroup, Clone, Debug, Default)]
pub(crate) struct UnlitMaterial {}

impl Material for UnlitMaterial {
    fn vertex_shader() -> ShaderRef {
        UNLIT.path.into()
    }

    fn fragment_shader() -> ShaderRef {
        UNLIT.path.into()
    }

    no_prepass_and_no_shadows!();

    fn specialize(
        _pipeline: &MaterialPipeline,
        descriptor: &mut RenderPipelineDescriptor,
        layout: &MeshVertexBufferLayoutRef,
        _key: MaterialPipelineKey<Self>,
    ) -> Result<(), SpecializedMeshPipelineError> {
        descriptor.vertex.buffers = vec![
            layout
                .0
                .get_layout(&[Mesh::ATTRIBUTE_POSITION.at_shader_location(0)])?,
        ];
        Ok(())
    }
}
