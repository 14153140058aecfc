// expect: pass
// a helper function for Ka·Ia, a var accumulator and Korean comments
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 주변 조명값 = 주변조명 계수 * 주변광의 색
fn ambient_of(k: f32, ia: vec3<f32>) -> vec3<f32> {
    return ia * k;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let objectColor = material.color; // 재질의 색
    var result = vec3<f32>(0.0, 0.0, 0.0);
    result += ambient_of(material.ka, light.ambient);
    // 조명색과 재질색은 성분별로 곱한다
    result = result * objectColor;
    return result;
}
