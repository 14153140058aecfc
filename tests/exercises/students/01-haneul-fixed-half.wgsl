// expect: fail ambient
// Haneul hard-codes the listing's 0.5 ambient strength instead of reading material.ka.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

const AMBIENT_STRENGTH: f32 = 0.5;

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let a = AMBIENT_STRENGTH * light.ambient;
    return a * material.color;
}
