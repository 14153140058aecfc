// What PhongMaterial's pipelines share, whichever formula they draw with (the course's in
// `phong.wgsl`, a student's in `exercise_material.wgsl`): the material's uniform and the mesh's
// vertex input.
#define_import_path phong_lab::material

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
