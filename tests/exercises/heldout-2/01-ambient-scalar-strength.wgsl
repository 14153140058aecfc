// expect: fail ambient
// LearnOpenGL habit: treats the ambient light as a scalar strength, takes only Ia's red channel.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambientStrength: f32 = material.ka * light.ambient.x;
    return ambientStrength * material.color;
}
