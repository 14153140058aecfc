// expect: fail distance
// Hyun remembers the lecture's Ip/d and divides the diffuse term by the distance already in exercise 2.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = toLight / d;
    let N = normalize(fragment.normal);
    let diffuse = material.kd * max(dot(N, L), 0.0) * (light.color / d);
    let ambient = material.ka * light.ambient;
    return (ambient + diffuse) * material.color;
}
