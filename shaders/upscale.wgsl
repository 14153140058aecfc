// The render scale's pass (src/material/render_scale.rs), in place of Bevy's upscaling: the
// view's main pass drew its viewport smaller, in the viewport's top-left corner of `picture`
// (the main texture); this pass, drawn over the viewport of the output only, spreads it: each
// pixel takes the value of the smaller picture's pixel it falls in (nearest, byte for byte: a
// textureLoad, no filtering). SRGB_TO_LINEAR: the main texture holds display bytes, decoded
// here as Bevy's blit decodes them, so that the sRGB output stores the same bytes.
#import bevy_core_pipeline::fullscreen_vertex_shader::FullscreenVertexOutput
#ifdef SRGB_TO_LINEAR
#import bevy_render::color_operations::srgb_to_linear
#endif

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
    var color = textureLoad(picture, vec2<i32>(scaled.origin + at), 0);
#ifdef SRGB_TO_LINEAR
    color = vec4(srgb_to_linear(color.rgb), color.a);
#endif
    return color;
}
