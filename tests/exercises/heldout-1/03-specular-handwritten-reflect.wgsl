// expect: pass
// Wrote the reflection by hand as R = 2(N.L)N - L, which equals reflect(-L, N).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn mirror(l: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    return 2.0 * dot(n, l) * n - l;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = mirror(L, N);
    let kd_term = material.kd * max(dot(N, L), 0.0);
    let ks_term = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = material.ka * light.ambient + (kd_term + ks_term) * light.color;
    return I * material.color;
}
