// expect: fail the cone factor is not clamped to 0…1 (negative outside the cone, above 1 inside)
// mistake on line 14: should be let cone = clamp((cos_theta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 스포트라이트 (안쪽 원뿔 ~ 바깥 원뿔 사이는 선형 보간)
fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toL = light.position - fragment.position;
    let d = length(toL);
    let L = toL / d;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let cos_theta = dot(-L, light.direction);
    let cone = (cos_theta - light.cos_outer) / (light.cos_inner - light.cos_outer);
    let kd_term = material.kd * max(dot(N, L), 0.0);
    let ks_term = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = material.ka * light.ambient + light.color * cone / d * (kd_term + ks_term);
    return I * material.color;
}
