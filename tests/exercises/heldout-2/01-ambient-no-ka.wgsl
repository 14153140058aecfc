// expect: fail ambient
// Forgot the coefficient Ka: just Ia * C.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let objectColor = material.color;
    let ambient = light.ambient;
    return ambient * objectColor;
}
