// expect: fail the diffuse term is divided by d although exercise 2 has no 1/d
// mistake on line 11: should be let diffuse = light.color * material.kd * max(dot(n, l), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let n = normalize(fragment.normal);
    let l = to_light / d;
    let ambient = material.ka * light.ambient;
    let diffuse = (light.color / d) * material.kd * max(dot(n, l), 0.0);
    return (ambient + diffuse) * material.color;
}
