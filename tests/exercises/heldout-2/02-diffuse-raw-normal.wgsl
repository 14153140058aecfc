// expect: fail normal
// Trusted the interpolated normal to be unit length and used it as is.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let L = normalize(light.position - fragment.position);
    let NdotL = max(dot(fragment.normal, L), 0.0);
    return (material.ka * light.ambient + material.kd * NdotL * light.color) * material.color;
}
