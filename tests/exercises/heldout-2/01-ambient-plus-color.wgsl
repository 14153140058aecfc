// expect: fail color
// Added the object colour instead of multiplying it in.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let amb = material.ka * light.ambient;
    return amb + material.color;
}
