// expect: fail ambient
// Alex reads "lightColor" in the handout's line and uses light.color (Ip) where Ia belongs.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // ambient = ambientStrength * lightColor
    let ambient = material.ka * light.color;
    return ambient * material.color;
}
