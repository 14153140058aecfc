// The bench's floor: the same mesh path as PhongMaterial (the mesh's world matrix, the view's
// projection), the position only, and one constant colour. No material can do less per pixel.
#import bevy_pbr::{mesh_functions, view_transformations::position_world_to_clip}

struct Vertex {
    @builtin(instance_index) instance_index: u32,
    @location(0) position: vec3<f32>,
}

@vertex
fn vertex(vertex: Vertex) -> @builtin(position) vec4<f32> {
    let world_from_local = mesh_functions::get_world_from_local(vertex.instance_index);
    let world = mesh_functions::mesh_position_local_to_world(world_from_local, vec4(vertex.position, 1.0));
    return position_world_to_clip(world.xyz);
}

@fragment
fn fragment() -> @location(0) vec4<f32> {
    return vec4(1.0, 0.5, 0.3, 1.0);
}
