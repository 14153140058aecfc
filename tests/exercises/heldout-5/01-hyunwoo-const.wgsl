// expect: fail the ambient coefficient is the first listing's constant 0.5 instead of material.ka
// mistake on line 8: should be let ambientLight = material.ka;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    //--- 주변 조명 계수: 0.0 <= ambientLight <= 1.0
    //--- (first listing of the handout)
    let ambientLight = 0.5;
    let ambient = ambientLight * light.ambient;
    let result = ambient * material.color;
    return result;
}
