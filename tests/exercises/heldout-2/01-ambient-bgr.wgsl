// expect: fail color
// Swizzled the material colour as .bgr (copied from a BGR image-loading snippet).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let c = material.color.bgr;
    return material.ka * light.ambient * c;
}
