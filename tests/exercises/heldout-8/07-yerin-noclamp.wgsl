// expect: fail the cone factor is not clamped to 0…1, so it goes above 1 inside the inner cone and below 0 outside the outer one
// mistake on line 14: should be let spot = clamp((cosTheta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let lightVec = light.position - fragment.position;
    let d = length(lightVec);
    let l = lightVec / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    // 스포트라이트: 원뿔 안쪽인지 확인
    let cosTheta = dot(-l, light.direction);
    let spot = (cosTheta - light.cos_outer) / (light.cos_inner - light.cos_outer);
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (material.ka * light.ambient + spot * light.color / d * (diffuse + specular)) * material.color;
}
