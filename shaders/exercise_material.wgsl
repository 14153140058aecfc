// PhongMaterial with a student's formula in place of the course's (exercise mode): the same
// bindings, vertex attributes and meshes as `phong.wgsl`, the student's `shade` per pixel or,
// for exercise 5, `vertex_color` per vertex with the colours interpolated (STUDENT_VERTEX). The
// app writes the import of the student's module in place of STUDENT_IMPORT. DIFFERENCE: the
// exercise window's third view, |yours − the course's formula| amplified 32× (one step of
// 1/255 shows), both evaluated where the exercise evaluates them.
#import bevy_pbr::mesh_view_bindings::view
#import phong_lab::lighting::{phong_lights, for_target}
#import phong_lab::lighting
#import phong_lab::exercise::{Fragment, Light, Material, texel}
#import phong_lab::material::{
    Vertex, material, material_surface, world_normal_as_transformed, world_vertex
}
STUDENT_IMPORT

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
    @location(3) uv: vec2<f32>,
    @location(4) student_color: vec3<f32>,
    // The course's formula per vertex (DIFFERENCE with STUDENT_VERTEX).
    @location(5) course_color: vec3<f32>,
}


// The scene's first light as the contract names it.
fn exercise_light() -> Light {
    let light = phong_lights.lights[0];
    let ip = light.color.rgb * light.color.w * light.position.w;
    return Light(
        light.position.xyz, ip, light.ambient.rgb, light.direction.xyz, light.cone.x, light.cone.y
    );
}

fn exercise_material() -> Material {
    return Material(material.color.rgb, material.ka, material.kd, material.ks, material.shininess);
}

@vertex
fn vertex(vertex: Vertex) -> VertexOutput {
    var out: VertexOutput;
    let world = world_vertex(vertex);
    out.world_position = world.position;
    out.clip_position = world.clip_position;
    out.world_normal = world.normal;
#ifdef TEXTURED
    out.uv = vertex.uv;
#else
    out.uv = vec2(0.0);
#endif
    out.student_color = vec3(0.0);
    out.course_color = vec3(0.0);
#ifdef STUDENT_VERTEX
    let normal = world_normal_as_transformed(vertex);
    let at = Fragment(out.world_position, normal, view.world_position, out.uv);
    // Clamped per vertex, as the course's Gouraud shading clamps each vertex's colour.
    out.student_color = clamp(vertex_color(at, exercise_light(), exercise_material()), vec3(0.0), vec3(1.0));
#ifdef DIFFERENCE
    let v = view.world_position - out.world_position;
    out.course_color = lighting::shade(material_surface(material.color.rgb), out.world_position, out.world_normal, v);
#endif
#endif
    return out;
}

@fragment
fn fragment(in: VertexOutput) -> @location(0) vec4<f32> {
#ifdef STUDENT_VERTEX
    let color = in.student_color;
#else
    let at = Fragment(in.world_position, in.world_normal, view.world_position, in.uv);
    let color = shade(at, exercise_light(), exercise_material());
#endif
#ifdef DIFFERENCE
#ifdef STUDENT_VERTEX
    let course = in.course_color;
#else
#ifdef TEXTURED
    let c = texel(in.uv) * material.color.rgb;
#else
    let c = material.color.rgb;
#endif
    let v = view.world_position - in.world_position;
    let course = lighting::shade(material_surface(c), in.world_position, in.world_normal, v);
#endif
    return for_target(abs(clamp(color, vec3(0.0), vec3(1.0)) - course) * 32.0, 1.0);
#else
    return for_target(color, 1.0);
#endif
}
