// The small object drawn at a light: the light's colour (dim grey when off), never lit.
#import bevy_pbr::forward_io::VertexOutput
#import phong_lab::lighting::{phong_lights, for_target}

// Mirrors LIGHT_OFF_MARKER_COLOR in src/material/marker.rs.
const OFF_COLOR: vec3<f32> = vec3(0.25, 0.25, 0.25);

@group(#{MATERIAL_BIND_GROUP}) @binding(0) var<uniform> light_slot: u32;
// Binding 1, the light buffer, is declared by phong_lab::lighting.

@fragment
fn fragment(in: VertexOutput) -> @location(0) vec4<f32> {
    let light = phong_lights.lights[min(light_slot, #{MAX_PHONG_LIGHTS}u - 1u)];
    let color = select(OFF_COLOR, clamp(light.color.rgb, vec3(0.0), vec3(1.0)), light.position.w > 0.5);
    return for_target(color, 1.0);
}
