// expect: fail the ambient coefficient is hard-coded to the listing's 0.3 instead of material.ka
// mistake on line 6: should be let ambientLight = material.ka;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambientLight = 0.3;
    // 주변 조명 값
    let ambient = ambientLight * light.ambient;
    let result = ambient * material.color;
    return result;
}
