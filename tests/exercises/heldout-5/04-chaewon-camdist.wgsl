// expect: fail d is measured from the point to the camera instead of to the light
// mistake on line 10: should be let dist = length(light.position - fragment.position);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    //--- 법선, 조명 방향, 시선 방향
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let dist = length(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let Ip = light.color / dist;
    let I = material.ka * light.ambient + Ip * (material.kd * max(dot(N, L), 0.0) + material.ks * pow(max(dot(V, R), 0.0), material.shininess));
    return I * material.color;
}
