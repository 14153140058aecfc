// Exercise mode's contract (labs.md §10 as the product documents it in README.md): what a
// student's file imports. The names are fixed: a solution written against them compiles
// unchanged. Everything is in world space.
//
//     #import phong_lab::exercise::{Fragment, Light, Material, texel}
//     fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32>
//
// (exercise 5 defines `vertex_color` with the same parameters instead, called per vertex).
#define_import_path phong_lab::exercise

struct Fragment {
    // FragPos: the point's world position.
    position: vec3<f32>,
    // Normal: the interpolated normal, NOT normalized.
    normal: vec3<f32>,
    // viewPos: the camera's position.
    view_position: vec3<f32>,
    uv: vec2<f32>,
}

struct Light {
    // lightPos.
    position: vec3<f32>,
    // Ip: the light's colour times its intensity (0 when the light is off).
    color: vec3<f32>,
    // Ia: the ambient light.
    ambient: vec3<f32>,
    // D: where a spot shines, unit length.
    direction: vec3<f32>,
    // A spot's cone: cos of its inner and outer angles.
    cos_inner: f32,
    cos_outer: f32,
}

struct Material {
    // objectColor, C.
    color: vec3<f32>,
    ka: f32,
    kd: f32,
    ks: f32,
    // n.
    shininess: f32,
}

#ifdef TEXTURED
@group(#{MATERIAL_BIND_GROUP}) @binding(2) var exercise_texture: texture_2d<f32>;
@group(#{MATERIAL_BIND_GROUP}) @binding(3) var exercise_sampler: sampler;
#endif

// The bound texture at uv, read with the case's filter; white without a texture. In a vertex
// stage (a scene's Gouraud shading with an exercise 6 file), its largest image: a vertex has no
// screen footprint to pick a mip level by.
fn texel(uv: vec2<f32>) -> vec3<f32> {
#ifdef TEXTURED
#ifdef VERTEX_STAGE
    return textureSampleLevel(exercise_texture, exercise_sampler, uv, 0.0).rgb;
#else
    return textureSample(exercise_texture, exercise_sampler, uv).rgb;
#endif
#else
    return vec3(1.0);
#endif
}
