// expect: fail color
// Priya returns Ka*Ia and never multiplies by the object's colour C.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // ambient term: Ka * Ia
    var result = light.ambient;
    result = result * material.ka;
    return result;
}
