// expect: fail ip
// Mixed up the two light colours: Ip in the ambient term, Ia in the diffuse term.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let ambient = material.ka * light.color;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.ambient;
    return (ambient + diffuse) * material.color;
}
