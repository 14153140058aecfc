// expect: fail normal
// Used the interpolated normal as is, assuming it is already unit length.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = fragment.normal;
    let L = normalize(light.position - fragment.position);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color;
    return (ambient + diffuse) * material.color;
}
