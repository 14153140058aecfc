// expect: fail the ambient term uses the light's colour Ip instead of the ambient colour Ia
// mistake on line 7: should be let ambient = ambientLight * light.ambient;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambientLight = material.ka;
    let ambient = ambientLight * light.color;
    let result = ambient * material.color;
    return result;
}
