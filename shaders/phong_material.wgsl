// What PhongMaterial's pipelines share, whichever formula they draw with (the course's in
// `phong.wgsl`, a student's in `exercise_material.wgsl`): the material's uniform and the mesh's
// vertex input.
#define_import_path phong_lab::material

#import bevy_pbr::{mesh_bindings::mesh, mesh_functions, view_transformations::position_world_to_clip}
#import bevy_render::maths::mat2x4_f32_to_mat3x3_unpack
#import phong_lab::lighting::SurfaceCoefficients

// Mirrors the `#[uniform(0)]` fields of `PhongMaterial`.
struct PhongMaterial {
    color: vec4<f32>,
    ka: f32,
    kd: f32,
    ks: f32,
    shininess: f32,
}

@group(#{MATERIAL_BIND_GROUP}) @binding(0) var<uniform> material: PhongMaterial;
// Binding 1, the light buffer, is declared by phong_lab::lighting; 2 and 3, the texture and
// its sampler, by the shader that reads them.

struct Vertex {
    @builtin(instance_index) instance_index: u32,
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
#ifdef TEXTURED
    @location(2) uv: vec2<f32>,
#endif
}

// A vertex in world space, and where it lands on screen.
struct WorldVertex {
    clip_position: vec4<f32>,
    position: vec3<f32>,
    normal: vec3<f32>,
}

fn world_vertex(vertex: Vertex) -> WorldVertex {
    let world_from_local = mesh_functions::get_world_from_local(vertex.instance_index);
    let position =
        mesh_functions::mesh_position_local_to_world(world_from_local, vec4(vertex.position, 1.0));
    // Bevy's helper multiplies by the inverse transpose of the model matrix, which keeps
    // normals perpendicular under non-uniform scale.
    let normal = mesh_functions::mesh_normal_local_to_world(vertex.normal, vertex.instance_index);
    return WorldVertex(position_world_to_clip(position.xyz), position.xyz, normal);
}

// The vertex's normal in world space by the inverse transpose, as `world_vertex`'s but not
// renormalized: the exercise contract's normal is not unit length, at a vertex of a scaled mesh
// as between vertices.
fn world_normal_as_transformed(vertex: Vertex) -> vec3<f32> {
    let transpose = mat2x4_f32_to_mat3x3_unpack(
        mesh[vertex.instance_index].local_from_world_transpose_a,
        mesh[vertex.instance_index].local_from_world_transpose_b,
    );
    return transpose * vertex.normal;
}

// The material's coefficients with the colour `color` (its own, or times a texel).
fn material_surface(color: vec3<f32>) -> SurfaceCoefficients {
    return SurfaceCoefficients(color, material.ka, material.kd, material.ks, material.shininess);
}
