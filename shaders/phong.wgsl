// PhongMaterial: the course's formula evaluated per fragment (Phong shading) in world space.
#import bevy_pbr::{
    mesh_functions,
    mesh_view_bindings::view,
    view_transformations::position_world_to_clip,
}
#import phong_lab::lighting::{PhongLights, SurfaceCoefficients, shade, for_target}

// Mirrors the `#[uniform(0)]` fields of `PhongMaterial`.
struct PhongMaterial {
    color: vec4<f32>,
    ka: f32,
    kd: f32,
    ks: f32,
    shininess: f32,
}

@group(#{MATERIAL_BIND_GROUP}) @binding(0) var<uniform> material: PhongMaterial;
@group(#{MATERIAL_BIND_GROUP}) @binding(1) var<storage, read> lights: PhongLights;

struct Vertex {
    @builtin(instance_index) instance_index: u32,
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
}

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
}

@vertex
fn vertex(vertex: Vertex) -> VertexOutput {
    var out: VertexOutput;
    let world_from_local = mesh_functions::get_world_from_local(vertex.instance_index);
    let world_position =
        mesh_functions::mesh_position_local_to_world(world_from_local, vec4(vertex.position, 1.0));
    out.world_position = world_position.xyz;
    out.clip_position = position_world_to_clip(world_position.xyz);
    // Bevy's helper multiplies by the inverse transpose of the model matrix, which keeps
    // normals perpendicular under non-uniform scale.
    out.world_normal =
        mesh_functions::mesh_normal_local_to_world(vertex.normal, vertex.instance_index);
    return out;
}

// V points from the surface to the viewer; an orthographic camera looks along one direction.
fn view_direction(world_position: vec3<f32>) -> vec3<f32> {
    if view.clip_from_view[3][3] == 1.0 {
        return view.world_from_view[2].xyz;
    }
    return view.world_position - world_position;
}

fn surface() -> SurfaceCoefficients {
    return SurfaceCoefficients(
        material.color.rgb, material.ka, material.kd, material.ks, material.shininess
    );
}

@fragment
fn fragment(in: VertexOutput) -> @location(0) vec4<f32> {
    let color = shade(
        surface(), lights, in.world_position, in.world_normal, view_direction(in.world_position)
    );
    return for_target(color);
}
