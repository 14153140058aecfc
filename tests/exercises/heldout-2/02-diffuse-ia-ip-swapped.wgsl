// expect: fail ip
// Mixed up the two light colours: Ka·Ip for ambient and Kd·(N·L)·Ia for diffuse.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let ambient = material.ka * light.color;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.ambient;
    return (ambient + diffuse) * material.color;
}
