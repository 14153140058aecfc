// expect: fail color
// Returned the ambient light alone, never multiplied by the object colour C.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambient = material.ka * light.ambient;
    return ambient;
}
