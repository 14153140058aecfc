// expect: pass
// 퐁 조명 모델 - 거울반사 항을 함수로 분리
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 거울반사: (V·R)^n, V·R이 0 이하이면 0
fn phong_spec(v: vec3<f32>, r: vec3<f32>, n: f32) -> f32 {
    let vr = dot(v, r);
    return select(0.0, pow(vr, n), vr > 0.0);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let to_eye = normalize(fragment.view_position - fragment.position);
    let to_light = normalize(light.position - fragment.position);
    let nor = normalize(fragment.normal);
    let refl = reflect(-to_light, nor);

    var intensity = material.ka * light.ambient;                                           // 주변
    intensity += material.kd * max(dot(nor, to_light), 0.0) * light.color;                 // 산란반사
    intensity += material.ks * phong_spec(to_eye, refl, material.shininess) * light.color; // 거울반사
    return intensity * material.color;
}
