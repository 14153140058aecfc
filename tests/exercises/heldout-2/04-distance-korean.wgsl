// expect: pass
// 거리 d로 나눠서 L을 정규화하고 (toLight / d), 확산·반사 항에만 1/d 적용.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 표면 → 광원 벡터와 거리
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    // 법선은 보간되어 길이가 1이 아님
    let n = normalize(fragment.normal);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    // 주변광은 거리와 무관
    let ambient = material.ka * light.ambient;
    let ip = light.color / d;
    let diffuse = material.kd * max(dot(n, l), 0.0) * ip;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * ip;
    return (ambient + diffuse + specular) * material.color;
}
