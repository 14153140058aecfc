// expect: fail Ka hard-coded as the listing's 0.3 instead of material.ka
// mistake on line 6: should be let ambientLight = material.ka;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambientLight = 0.3;                       // 주변 조명 계수: 0.0 ≤ ambientLight ≤ 1.0
    let ambient = ambientLight * light.ambient;   // 주변 조명 값
    let result = ambient * material.color;        // 객체의 색과 주변조명값을 곱한다
    return result;
}
