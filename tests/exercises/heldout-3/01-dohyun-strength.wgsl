// expect: fail constant ambient strength 0.1 used instead of material.ka
// mistake on line 7: should be let ambientStrength = material.ka;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // ported from my OpenGL homework
    let ambientStrength = 0.1;
    let ambient = ambientStrength * light.ambient;
    let result = ambient * material.color;
    return result;
}
