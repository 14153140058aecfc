// expect: pass
// the cone factor in a helper, an early return with ambient only outside the cone, D renormalized
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 스포트라이트 원뿔 계수: 안쪽 원뿔 안에서 1, 바깥 원뿔 밖에서 0
fn spot_factor(l: vec3<f32>, light: Light) -> f32 {
    let axis = normalize(light.direction);
    let cos_theta = dot(-l, axis);
    let t = (cos_theta - light.cos_outer) / (light.cos_inner - light.cos_outer);
    return clamp(t, 0.0, 1.0);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let ambient = material.ka * light.ambient;
    let cone = spot_factor(l, light);
    // 원뿔 밖: 주변 조명만
    if (cone <= 0.0) {
        return ambient * material.color;
    }
    let n = normalize(fragment.normal);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (ambient + light.color * (cone / d) * (diffuse + specular)) * material.color;
}
