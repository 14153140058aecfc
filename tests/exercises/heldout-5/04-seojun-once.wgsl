// expect: pass
// helper functions per term, distance(), and Ip/d applied once to the sum of diffuse and specular
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 산란반사: Kd * max(N·L, 0)
fn lambert(n: vec3<f32>, l: vec3<f32>, kd: f32) -> f32 {
    return kd * max(dot(n, l), 0.0);
}

// 거울반사: Ks * max(V·R, 0)^n
fn phong_spec(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, ks: f32, shininess: f32) -> f32 {
    let r = reflect(-l, n);
    return ks * pow(max(dot(v, r), 0.0), shininess);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let d = distance(light.position, fragment.position);
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let direct = lambert(n, l, material.kd) + phong_spec(n, l, v, material.ks, material.shininess);
    // I = Ka·Ia + (Ip/d)·(Kd·max(N·L,0) + Ks·max(V·R,0)^n)
    let i = material.ka * light.ambient + light.color * direct / d;
    return i * material.color;
}
