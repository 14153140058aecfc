// expect: pass
// Tom writes the whole ambient formula Ka*Ia*C as one return expression.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    return material.ka * light.ambient * material.color;
}
