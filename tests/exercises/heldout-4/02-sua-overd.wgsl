// expect: fail the diffuse term is divided by d although exercise 2 has no 1/d
// mistake on line 12: should be let diffuse = material.kd * nDotL * light.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 강의 공식: I = Ka·Ia + Ip/d · Kd·(N·L)
fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let dist = length(toLight);
    let L = toLight / dist;
    let nDotL = max(dot(N, L), 0.0);
    let diffuse = material.kd * nDotL * light.color / dist;
    let ambient = material.ka * light.ambient;
    return (ambient + diffuse) * material.color;
}
