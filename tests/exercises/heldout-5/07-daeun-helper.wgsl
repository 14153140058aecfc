// expect: pass
// a helper function for the cone with saturate(), and an early return of the ambient term outside the cone
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 원뿔 계수: 안쪽 원뿔 안 1, 바깥 원뿔 밖 0, 그 사이는 cos에 선형
fn spot_factor(cos_theta: f32, cos_inner: f32, cos_outer: f32) -> f32 {
    return saturate((cos_theta - cos_outer) / (cos_inner - cos_outer));
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambient = material.ka * light.ambient * material.color;
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let axis = normalize(light.direction);
    let k = spot_factor(dot(-l, axis), light.cos_inner, light.cos_outer);
    if (k <= 0.0) {
        // 원뿔 밖: 주변 조명만
        return ambient;
    }
    let n = normalize(fragment.normal);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return ambient + light.color * (k / d) * (diffuse + specular) * material.color;
}
