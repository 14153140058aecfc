// expect: pass
// a helper function for Ka·Ia written per channel, a var accumulator, Korean comments
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 주변 조명 계수와 주변 조명 색을 곱한다: Ka * Ia
fn ambient_intensity(coef: f32, ia: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(coef * ia.r, coef * ia.g, coef * ia.b);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 주변 조명값
    let i_amb = ambient_intensity(material.ka, light.ambient);
    // 객체의 색과 성분별로 곱해서 최종 색
    var result = i_amb;
    result = result * material.color;
    return result;
}
