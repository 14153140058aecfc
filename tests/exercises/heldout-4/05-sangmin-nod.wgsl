// expect: fail no 1/d in the per-vertex formula (exercise 3's listing moved to the vertex stage)
// mistake on line 16: should be let intensity = ambient + light.color / d * (diffuse + specular);
#import phong_lab::exercise::{Fragment, Light, Material}

// 고라우드: 조명 계산을 버텍스 단계에서 한다
fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let to_light = light.position - vertex.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    let ambient = material.ka * light.ambient;
    let intensity = ambient + light.color * (diffuse + specular);    // 버텍스의 밝기
    return intensity * material.color;
}
