// PhongMaterial: the course's formula in world space, in the lecture's three shading modes,
// chosen by a shader def: SHADING_FLAT (one colour per triangle, from the face normal),
// SHADING_GOURAUD (the formula per vertex, colours interpolated), or neither: Phong shading
// (normals interpolated, the formula per pixel). TEXTURED: C = texel(u, v) ⊙ colour at each
// pixel; flat shading then multiplies its triangle's I by each pixel's C, Gouraud shading
// interpolates the vertices' I and multiplies by the pixel's C. UNLIT: the pixel is C.
// COMPARE_VIEWS: the three modes side by side, one per view (flat | Gouraud | Phong, left to
// right): each view's third of the target picks its mode, with the same code as the single
// modes. FLAT_OUTPUT and GOURAUD_OUTPUT say which modes' interpolants the vertex writes.
// TRANSLUCENT: the pixel's alpha (texel alpha × colour alpha) blends it over what is behind.
// STUDENT_FORMULA (`--formula FILE`): a student's formula in place of the course's, in every
// mode, summed over the lights by `student_lights.wgsl`; the app compiles this file again with
// the line STUDENT_LIGHTS_IMPORT below replaced by that module's import.
#import bevy_pbr::mesh_view_bindings::view
#import phong_lab::lighting::{SurfaceCoefficients, shade, total_intensity, for_target}
#import phong_lab::material::{
    Vertex, material, material_surface, world_normal_as_transformed, world_vertex
}
// STUDENT_LIGHTS_IMPORT

#ifdef TEXTURED
#ifdef STUDENT_FORMULA
// The contract's binding, the one the student's `texel` reads.
#import phong_lab::exercise::{exercise_texture as base_texture, exercise_sampler as base_sampler}
#else
@group(#{MATERIAL_BIND_GROUP}) @binding(2) var base_texture: texture_2d<f32>;
@group(#{MATERIAL_BIND_GROUP}) @binding(3) var base_sampler: sampler;
#endif
#endif

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
#ifdef FLAT_OUTPUT
    // The triangle's first (provoking) vertex, where flat shading evaluates the formula.
    @location(2) @interpolate(flat) flat_position: vec3<f32>,
#endif
#ifdef GOURAUD_OUTPUT
    // Untextured: the vertex's clamp(I ⊙ C), as the lecture's Gouraud shading; textured: its I.
    @location(4) vertex_color: vec3<f32>,
#endif
#ifdef TEXTURED
    @location(3) uv: vec2<f32>,
#endif
}

@vertex
fn vertex(vertex: Vertex) -> VertexOutput {
    var out: VertexOutput;
    let world = world_vertex(vertex);
    out.world_position = world.position;
    out.clip_position = world.clip_position;
    out.world_normal = world.normal;
#ifdef FLAT_OUTPUT
    out.flat_position = world.position;
#endif
#ifdef TEXTURED
    out.uv = vertex.uv;
#endif
#ifdef GOURAUD_OUTPUT
    // Comparing, every view's vertices evaluate it, though only the Gouraud view shows it: a
    // branch on the view's uniform here is what lavapipe recompiles at every bind (see
    // `view_direction`), and a vertex has no pixel column to tell its view by.
    out.vertex_color = vertex_formula(vertex, out.world_position, out.world_normal);
#endif
    return out;
}

const FLAT: u32 = 0u;
const GOURAUD: u32 = 1u;
const PHONG: u32 = 2u;

// Which mode the pixel in column `x` (of the target) computes: the pipeline's, or, comparing,
// its view's (views are a third of the target wide, from its left edge). From the pixel's
// column rather than from the view's uniform alone: lavapipe compiles a stage again at every
// bind while it branches on a uniform value (see `view_direction`).
fn shading_mode(x: f32) -> u32 {
#ifdef COMPARE_VIEWS
    return u32(clamp(floor(x / max(view.viewport.z, 1.0)), 0.0, 2.0));
#else ifdef SHADING_FLAT
    return FLAT;
#else ifdef SHADING_GOURAUD
    return GOURAUD;
#else
    return PHONG;
#endif
}

// Gouraud shading's value at a vertex: clamp(I ⊙ C) untextured, I alone when textured (the
// pixel's texel multiplies it).
fn vertex_formula(vertex: Vertex, position: vec3<f32>, normal: vec3<f32>) -> vec3<f32> {
#ifdef STUDENT_FORMULA
    return student_vertex_formula(vertex, position);
#else ifdef TEXTURED
    return total_intensity(surface(), position, normal, view_direction(position));
#else
    return shade(surface(), position, normal, view_direction(position));
#endif
}

#ifdef STUDENT_FORMULA
// The student's Gouraud value, with the contract's normal (not renormalized). Textured, C is 1
// here and the pixel's C multiplies the interpolated sum, as the course's; unless the student
// reads the texel (exercise 6): then the vertex's value is the colour, clamped.
fn student_vertex_formula(vertex: Vertex, position: vec3<f32>) -> vec3<f32> {
    let normal = world_normal_as_transformed(vertex);
    var s = surface();
#ifdef TEXTURED
#ifdef STUDENT_READS_TEXEL
    let total = student_lights_sum(s, position, normal, view_direction(position), vertex.uv);
    return clamp(total, vec3(0.0), vec3(1.0));
#else
    s.color = vec3(1.0);
    return student_lights_sum(s, position, normal, view_direction(position), vertex.uv);
#endif
#else
    let total = student_lights_sum(s, position, normal, view_direction(position), vec2(0.0));
    return clamp(total, vec3(0.0), vec3(1.0));
#endif
}
#endif

// The formula's value at a point, clamp(I ⊙ C): the course's, or the student's summed over the
// lights (STUDENT_FORMULA).
fn point_formula(s: SurfaceCoefficients, position: vec3<f32>, normal: vec3<f32>, uv: vec2<f32>) -> vec3<f32> {
#ifdef STUDENT_FORMULA
    let total = student_lights_sum(s, position, normal, view_direction(position), uv);
    return clamp(total, vec3(0.0), vec3(1.0));
#else
    return shade(s, position, normal, view_direction(position));
#endif
}

// V points from the surface to the viewer; an orthographic camera looks along one direction.
// A select, not an `if`: lavapipe (Mesa 22.3) specialises a stage that branches on a uniform
// value for that value and compiles the stage again each time the view's uniform is bound,
// every frame, without freeing the code (docs/lavapipe-memory.md).
fn view_direction(world_position: vec3<f32>) -> vec3<f32> {
    let orthographic = view.clip_from_view[3][3] == 1.0;
    return select(view.world_position - world_position, view.world_from_view[2].xyz, orthographic);
}

fn surface() -> SurfaceCoefficients {
    return material_surface(material.color.rgb);
}

// The pixel's C and alpha: the material's colour, times the texel there when textured.
fn base_color(in: VertexOutput) -> vec4<f32> {
#ifdef TEXTURED
    return textureSample(base_texture, base_sampler, in.uv) * material.color;
#else
    return material.color;
#endif
}

// What the pixel's alpha does: a translucent material blends by it (the pipeline's blend is
// α·source + (1 − α)·behind), an opaque one covers what is behind whatever its alpha.
fn coverage(alpha: f32) -> f32 {
#ifdef TRANSLUCENT
    return alpha;
#else
    return 1.0;
#endif
}

@fragment
fn fragment(in: VertexOutput) -> @location(0) vec4<f32> {
    let base = base_color(in);
    var s = surface();
#ifndef STUDENT_READS_TEXEL
    s.color = base.rgb;
#endif
#ifdef UNLIT
    let color = base.rgb;
#else
#ifdef FLAT_OUTPUT
    // Taken before any branch: derivatives need every pixel of the quad.
    let dx = dpdx(in.world_position);
    let dy = dpdy(in.world_position);
#endif
    let mode = shading_mode(in.clip_position.x);
    var color = vec3(0.0);
    if mode == FLAT {
#ifdef FLAT_OUTPUT
        color = flat_shading(s, in.flat_position, dx, dy, pixel_uv(in));
#endif
    } else if mode == GOURAUD {
#ifdef GOURAUD_OUTPUT
#ifdef TEXTURED
#ifdef STUDENT_READS_TEXEL
        color = in.vertex_color;
#else
        color = in.vertex_color * base.rgb;
#endif
#else
        color = in.vertex_color;
#endif
#endif
    } else {
        color = point_formula(s, in.world_position, in.world_normal, pixel_uv(in));
    }
#endif
    return for_target(color, coverage(base.a));
}

// The formula at the triangle's first vertex with its plane's normal (from the screen-space
// derivatives of the position), turned to face the viewer (only front faces are drawn).
fn flat_shading(
    s: SurfaceCoefficients, position: vec3<f32>, dx: vec3<f32>, dy: vec3<f32>, uv: vec2<f32>
) -> vec3<f32> {
    let v = view_direction(position);
    var face = normalize(cross(dx, dy));
    if dot(face, v) < 0.0 {
        face = -face;
    }
    return point_formula(s, position, face, uv);
}

fn pixel_uv(in: VertexOutput) -> vec2<f32> {
#ifdef TEXTURED
    return in.uv;
#else
    return vec2(0.0);
#endif
}
