// expect: fail ambient
// Copied the handout's "ambientLight * lightColor" literally and used light.color (Ip) for Ia.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambientStrength = material.ka;
    let ambient = ambientStrength * light.color;
    return ambient * material.color;
}
