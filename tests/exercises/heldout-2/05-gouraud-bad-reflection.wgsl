// expect: fail reflect
// Hand-written reflection with the sign wrong: R = L - 2(N·L)N (that is reflect(L, N)).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(vertex.normal);
    let L = normalize(light.position - vertex.position);
    let V = normalize(vertex.view_position - vertex.position);
    let R = L - 2.0 * dot(N, L) * N;
    let d = length(light.position - vertex.position);
    let I = material.ka * light.ambient
        + (light.color / d) * (material.kd * max(dot(N, L), 0.0) + material.ks * pow(max(dot(V, R), 0.0), material.shininess));
    return I * material.color;
}
