// expect: fail the object colour is added to the ambient light instead of multiplied
// mistake on line 8: should be return amb * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // ambient = Ka * Ia
    let amb = material.ka * light.ambient;
    return amb + material.color;
}
