// expect: pass
// 스포트라이트: 각도 비교를 if문으로 (cos 값이 클수록 안쪽)
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let ambient = material.ka * light.ambient;    // 주변 조명은 원뿔과 관계없음

    let cos_theta = dot(-l, normalize(light.direction));
    var cone = 1.0;                               // 안쪽 원뿔 안
    if cos_theta <= light.cos_outer {
        cone = 0.0;                               // 바깥 원뿔 밖
    } else if cos_theta < light.cos_inner {
        cone = (cos_theta - light.cos_outer) / (light.cos_inner - light.cos_outer);
    }

    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (ambient + light.color * (cone / d) * (diffuse + specular)) * material.color;
}
