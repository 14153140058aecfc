// expect: pass
// Normalizes by hand with inverseSqrt; max with an abstract-int 0 literal (valid WGSL).
#import phong_lab::exercise::{Fragment, Light, Material}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = fragment.normal * inverseSqrt(dot(fragment.normal, fragment.normal));
    let toL = light.position - fragment.position;
    let l = toL * inverseSqrt(dot(toL, toL));
    return (material.ka * light.ambient + material.kd * max(dot(n, l), 0) * light.color) * material.color;
}
