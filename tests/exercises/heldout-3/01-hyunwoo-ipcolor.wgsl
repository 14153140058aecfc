// expect: fail ambient uses the light colour Ip (light.color) instead of the ambient light Ia
// mistake on line 7: should be let ambient = material.ka * light.ambient;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // ambient = Ka * Ia
    let ambient = material.ka * light.color;
    return ambient * material.color;
}
