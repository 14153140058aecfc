// expect: fail the ambient term uses the light's colour Ip instead of the ambient colour Ia
// mistake on line 7: should be let ambient = ambientStrength * light.ambient;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambientStrength = material.ka;
    let ambient = ambientStrength * light.color; // 강의 코드: ambientLight * lightColor
    let result = ambient * material.color;
    return result;
}
