// expect: pass
// 실습 1: 주변 조명만 (Ka·Ia ⊙ C)
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 주변 조명값 = 주변조명 계수 * 주변광 색
fn ambient_of(light: Light, material: Material) -> vec3<f32> {
    return light.ambient * material.ka;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 객체의 색과 곱해서 최종 색 (0~1 범위로 자르기)
    let result = material.color * ambient_of(light, material);
    return clamp(result, vec3<f32>(0.0), vec3<f32>(1.0));
}
