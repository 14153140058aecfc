// expect: pass
// 실습 4: 최종 공식 I = Ka·Ia + Ip/d·(Kd·(N·L) + Ks·(V·R)^n)
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let to_light = light.position - fragment.position;
    let inv_d = inverseSqrt(dot(to_light, to_light));   // 1/d
    let L = to_light * inv_d;                           // 단위 벡터
    let N = normalize(fragment.normal);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);

    let kd_part = material.kd * max(dot(N, L), 0.0);
    let ks_part = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    // 거리로는 한 번만 나눈다 (주변 조명은 거리와 무관)
    let I = material.ka * light.ambient + light.color * inv_d * (kd_part + ks_part);
    return I * material.color;
}
