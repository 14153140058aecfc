// expect: pass
// Straight from the handout: ambient = Ka * Ia, result = ambient * objectColor.
#import phong_lab::exercise::{Fragment, Light, Material}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambient = material.ka * light.ambient;
    let result = ambient * material.color;
    return result;
}
