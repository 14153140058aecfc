// expect: pass
// 실습 7: 스포트라이트 - 원뿔 계수는 산란반사와 거울반사에만 곱한다 (주변 조명은 그대로)
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 원뿔 계수: cosθ = (-L)·D, 안쪽 원뿔 안은 1, 바깥 원뿔 밖은 0, 그 사이는 선형
fn spot_factor(l: vec3<f32>, light: Light) -> f32 {
    let cos_theta = dot(light.direction, -l);
    let width = light.cos_inner - light.cos_outer;
    return saturate((cos_theta - light.cos_outer) / width);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normal_dir = normalize(fragment.normal);
    let light_vec = light.position - fragment.position;
    let dist = length(light_vec);
    let light_dir = light_vec / dist;
    let eye_dir = normalize(fragment.view_position - fragment.position);
    let refl = reflect(-light_dir, normal_dir);

    let spot = spot_factor(light_dir, light);
    let direct = material.kd * max(dot(normal_dir, light_dir), 0.0)
        + material.ks * pow(max(dot(eye_dir, refl), 0.0), material.shininess);
    let intensity = material.ka * light.ambient + light.color * (spot / dist) * direct;
    return intensity * material.color;
}
