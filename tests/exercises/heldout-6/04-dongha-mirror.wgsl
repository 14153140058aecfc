// expect: fail the hand-written reflection drops the factor 2: R = (N·L)N − L instead of 2(N·L)N − L
// mistake on line 7: should be return 2.0 * dot(n, l) * n - l;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 반사 방향 벡터
fn mirror(l: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    return dot(n, l) * n - l;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let delta = light.position - fragment.position;
    let d = length(delta);
    let l = delta / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = mirror(l, n);
    let kd_term = material.kd * max(dot(n, l), 0.0);
    let ks_term = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    let color = material.ka * light.ambient + light.color / d * (kd_term + ks_term);
    return color * material.color;
}
