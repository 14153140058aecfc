// expect: pass
// Exercise 5: per-vertex, inverseSqrt for every length, 1/d reused from L.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let base = material.color;
    let ambient = material.ka * light.ambient;

    let to_light = light.position - vertex.position;
    let inv_d = inverseSqrt(dot(to_light, to_light));
    let L = to_light * inv_d;
    let N = vertex.normal * inverseSqrt(dot(vertex.normal, vertex.normal));
    let to_eye = vertex.view_position - vertex.position;
    let V = to_eye * inverseSqrt(dot(to_eye, to_eye));

    let s = pow(max(dot(V, reflect(-L, N)), 0.0), material.shininess);
    let k = material.kd * max(dot(N, L), 0.0) + material.ks * s;
    return (ambient + light.color * (k * inv_d)) * base;
}
