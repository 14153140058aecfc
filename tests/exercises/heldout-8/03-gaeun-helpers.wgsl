// expect: pass
// one helper function per term, R written out as 2(N·L)N − L, max(0, x) with the zero first
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn ambient_term(light: Light, material: Material) -> vec3<f32> {
    return light.ambient * material.ka;
}

fn diffuse_term(N: vec3<f32>, L: vec3<f32>, light: Light, material: Material) -> vec3<f32> {
    return light.color * material.kd * max(0.0, dot(N, L));
}

fn specular_term(N: vec3<f32>, L: vec3<f32>, V: vec3<f32>, light: Light, material: Material) -> vec3<f32> {
    // 반사 벡터 R = 2(N·L)N - L
    let R = 2.0 * dot(N, L) * N - L;
    let VdotR = max(0.0, dot(V, R));
    return light.color * material.ks * pow(VdotR, material.shininess);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let I = ambient_term(light, material) + diffuse_term(N, L, light, material) + specular_term(N, L, V, light, material);
    return I * material.color;
}
