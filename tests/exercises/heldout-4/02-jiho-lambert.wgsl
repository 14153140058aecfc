// expect: pass
// 실습 2: 주변 조명 + 산란반사 조명 (1/d 없음, 강의 코드 그대로)
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 램버트 코사인 법칙: cosθ = N·L, 음수는 0으로
fn lambert(n: vec3<f32>, l: vec3<f32>) -> f32 {
    return clamp(dot(l, n), 0.0, 1.0);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 보간된 노말은 길이가 1이 아니므로 정규화
    let nrm = fragment.normal * inverseSqrt(dot(fragment.normal, fragment.normal));
    let toLight = light.position - fragment.position;
    let ldir = normalize(toLight);
    let diff = lambert(nrm, ldir) * material.kd;
    let amb = light.ambient * material.ka;
    return material.color * (amb + light.color * diff);
}
