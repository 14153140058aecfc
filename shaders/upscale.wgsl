// The render scale's pass (src/material/render_scale.rs): the view's main pass drew its
// viewport smaller, in the viewport's top-left corner; that picture was copied out to
// `picture`, and this pass, drawn over the viewport only, spreads it: each pixel takes the value
// of the smaller picture's pixel it falls in (nearest, byte for byte: a textureLoad, no
// filtering).
#import bevy_core_pipeline::fullscreen_vertex_shader::FullscreenVertexOutput

struct ScaledView {
    origin: vec2<f32>,
    size: vec2<f32>,
    ratio: vec2<f32>,
    drawn: vec2<f32>,
}

@group(0) @binding(0) var picture: texture_2d<f32>;
@group(0) @binding(1) var<uniform> scaled: ScaledView;

@fragment
fn fragment(in: FullscreenVertexOutput) -> @location(0) vec4<f32> {
    let offset = floor(in.position.xy) - scaled.origin;
    let at = clamp(floor(offset * scaled.ratio), vec2(0.0), scaled.drawn - 1.0);
    return textureLoad(picture, vec2<i32>(at), 0);
}
