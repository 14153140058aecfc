// expect: fail shininess
// Halved the exponent ("Gouraud looks too sharp"): pow(max(V·R,0), n / 2).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let l = normalize(light.position - vertex.position);
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let d = length(light.position - vertex.position);
    let spec = pow(max(dot(v, r), 0.0), material.shininess / 2.0);
    let I = material.ka * light.ambient + light.color / d * (material.kd * max(dot(n, l), 0.0) + material.ks * spec);
    return I * material.color;
}
