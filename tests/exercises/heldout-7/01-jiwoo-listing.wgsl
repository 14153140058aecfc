// expect: fail the ambient term uses the light's colour Ip instead of the ambient colour Ia
// mistake on line 7: should be let ambient = material.ka * light.ambient;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 주변 조명값 = 주변 조명 계수 * 조명 색 (강의 자료)
    let ambient = material.ka * light.color;
    return ambient * material.color;
}
