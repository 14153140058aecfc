// expect: fail ambient scaled by Kd (material.kd) instead of Ka
// mistake on line 7: should be color = color * material.ka;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    var color = light.ambient * material.color;
    color = color * material.kd;
    return color;
}
