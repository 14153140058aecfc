// expect: pass
// Straight from the lesson: Ka times Ia, then times the object colour.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambient = material.ka * light.ambient;
    let result = ambient * material.color;
    return result;
}
