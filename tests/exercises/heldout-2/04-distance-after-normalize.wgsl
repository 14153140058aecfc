// expect: fail distance
// Reused the variable: took length() of L after normalizing it, so d is always 1.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    var L = light.position - fragment.position;
    L = normalize(L);
    let d = length(L);
    let N = normalize(fragment.normal);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let Ip = light.color / d;
    return (material.ka * light.ambient
        + material.kd * max(dot(N, L), 0.0) * Ip
        + material.ks * pow(max(dot(V, R), 0.0), material.shininess) * Ip) * material.color;
}
