// expect: pass
// 스포트라이트: D는 광원→표면 방향이므로 cosθ = dot(-L, D); 원뿔 계수는 주변광에 곱하지 않음.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let n = normalize(fragment.normal);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    // 원뿔 계수 (안쪽 1, 바깥 0, 사이 선형)
    var cone = (dot(-l, light.direction) - light.cos_outer) / (light.cos_inner - light.cos_outer);
    cone = min(max(cone, 0.0), 1.0);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (ambient + cone * light.color / d * (diffuse + specular)) * material.color;
}
