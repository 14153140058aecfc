// expect: fail the object's colour C (material.color) is never multiplied in
// mistake on line 7: should be return material.ka * light.ambient * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // I = Ka * Ia
    return material.ka * light.ambient;
}
