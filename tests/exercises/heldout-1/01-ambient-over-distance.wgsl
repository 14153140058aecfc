// expect: fail ambient
// Thought every light term fades with distance and divided the ambient term by d.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let d = length(light.position - fragment.position);
    let ambient = material.ka * light.ambient / d;
    return ambient * material.color;
}
