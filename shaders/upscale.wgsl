// The render scale's pass (src/material/render_scale.rs): the view's main pass drew its
// viewport smaller, in the viewport's top-left corner; this spreads that picture over the
// viewport, each pixel taking the value of the smaller picture's pixel it falls in (nearest,
// byte for byte: a textureLoad, no filtering). Pixels outside the viewport are copied as they
// are, for the views that share the target.
#import bevy_core_pipeline::fullscreen_vertex_shader::FullscreenVertexOutput

struct ScaledView {
    origin: vec2<f32>,
    size: vec2<f32>,
    ratio: vec2<f32>,
    drawn: vec2<f32>,
}

@group(0) @binding(0) var source: texture_2d<f32>;
@group(0) @binding(1) var<uniform> scaled: ScaledView;

@fragment
fn fragment(in: FullscreenVertexOutput) -> @location(0) vec4<f32> {
    let pixel = floor(in.position.xy);
    let offset = pixel - scaled.origin;
    let inside = all(offset >= vec2(0.0)) && all(offset < scaled.size);
    let at = select(pixel, scaled.origin + min(floor(offset * scaled.ratio), scaled.drawn - 1.0), inside);
    return textureLoad(source, vec2<i32>(at), 0);
}
