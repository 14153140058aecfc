// expect: fail light
// Computed L from the camera instead of the light (a "headlight"): normalize(viewPos - FragPos).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(fragment.view_position - fragment.position);
    let d = max(dot(n, l), 0.0);
    return (material.ka * light.ambient + material.kd * d * light.color) * material.color;
}
