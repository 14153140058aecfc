// expect: fail the object's colour C is never multiplied in: it returns Ka·Ia alone
// mistake on line 9: should be return ambient * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ia = light.ambient;
    let ka = material.ka;
    let ambient = ka * ia;
    return ambient;
}
