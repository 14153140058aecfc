// expect: fail Ks is put inside the power, giving (Ks·V·R)^n instead of Ks·(V·R)^n
// mistake on line 14: should be let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
#import phong_lab::exercise::{Fragment, Light, Material}

// 버텍스 셰이더에서 조명 계산 (고라우드)
fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let to_light = light.position - vertex.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = pow(material.ks * max(dot(v, r), 0.0), material.shininess);
    let intensity = material.ka * light.ambient + light.color / d * (diffuse + specular);
    return intensity * material.color;
}
