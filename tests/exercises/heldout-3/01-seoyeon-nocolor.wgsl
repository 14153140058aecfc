// expect: fail object colour C never multiplied in
// mistake on line 8: should be return ka * ia * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ka = material.ka;
    let ia = light.ambient;
    return ka * ia;
}
