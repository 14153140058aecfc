// expect: pass
// 한국어 주석 스타일; 주변광 = Ka·Ia, 그 다음 재질의 색을 곱함 (accumulated in a var).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 주변광 (ambient)
    var gyeolgwa = light.ambient;
    gyeolgwa *= material.ka;
    // 재질의 색 곱하기
    gyeolgwa = gyeolgwa * material.color;
    return gyeolgwa;
}
