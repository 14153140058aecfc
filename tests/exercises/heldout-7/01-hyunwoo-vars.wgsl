// expect: fail the object's colour C is never multiplied in
// mistake on line 8: should be var color: vec3<f32> = ka * ia * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    var ia: vec3<f32> = light.ambient;
    var ka: f32 = material.ka;
    var color: vec3<f32> = ka * ia;
    return color;
}
