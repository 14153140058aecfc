// expect: pass
// the cone factor in a helper with if/else branches (1 inside, 0 outside, a linear ramp between), Korean comments
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 스포트라이트 원뿔 계수: 안쪽 원뿔 안은 1, 바깥 원뿔 밖은 0, 그 사이는 cos에 대해 선형
fn spot_factor(cos_theta: f32, cos_in: f32, cos_out: f32) -> f32 {
    if (cos_theta >= cos_in) {
        return 1.0;
    } else if (cos_theta <= cos_out) {
        return 0.0;
    }
    return (cos_theta - cos_out) / (cos_in - cos_out);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let p_to_l = light.position - fragment.position;
    let d = length(p_to_l);
    let l = p_to_l / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    // 광원에서 점으로 향하는 방향(-L)과 스포트라이트 방향 D 사이의 cos
    let spot = spot_factor(dot(-l, normalize(light.direction)), light.cos_inner, light.cos_outer);
    let diff = material.kd * max(dot(n, l), 0.0);
    let spec = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    // 주변 조명은 원뿔과 무관
    let i = material.ka * light.ambient + spot * (light.color / d) * (diff + spec);
    return i * material.color;
}
