// expect: pass
// Writes the reflection by hand, R = 2(N·L)N − L, which equals reflect(−L, N).
#import phong_lab::exercise::{Fragment, Light, Material}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = 2.0 * dot(N, L) * N - L;
    let kd_term = material.kd * max(dot(N, L), 0.0);
    let ks_term = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (material.ka * light.ambient + (kd_term + ks_term) * light.color) * material.color;
}
