// expect: fail ip
// Emma computes Kd*max(N.L, 0) but never multiplies it by the light's colour Ip.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let nrm = normalize(fragment.normal);
    let dir = normalize(light.position - fragment.position);
    let diffuseStrength = material.kd * max(dot(nrm, dir), 0.0);
    let total = material.ka * light.ambient + vec3(diffuseStrength);
    return total * material.color;
}
