// expect: fail the ambient coefficient is the listing's constant 0.3 instead of the material's Ka
// mistake on line 7: should be let ambientLight = material.ka;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    //--- 주변 조명 계수
    let ambientLight = 0.3;
    //--- 주변 조명 값
    let ambient = ambientLight * light.ambient;
    //--- 최종 객체 색상
    return ambient * material.color;
}
