// expect: fail distance
// Divided the diffuse term by the distance already in exercise 2 (1/d is not due yet).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    let dist = length(toLight);
    let n = normalize(fragment.normal);
    let l = toLight / dist;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color / dist;
    return (material.ka * light.ambient + diffuse) * material.color;
}
