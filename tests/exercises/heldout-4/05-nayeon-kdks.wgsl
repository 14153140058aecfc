// expect: fail the specular term uses Kd instead of Ks
// mistake on line 14: should be let spec = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
#import phong_lab::exercise::{Fragment, Light, Material}

// 고라우드 셰이딩: 버텍스 단위 조명
fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let to_l = light.position - vertex.position;
    let d = length(to_l);
    let l = to_l / d;
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let diff = material.kd * max(dot(n, l), 0.0);                            // 산란반사
    let spec = material.kd * pow(max(dot(v, r), 0.0), material.shininess);   // 거울반사
    let amb = material.ka * light.ambient;                                   // 주변
    return (amb + (diff + spec) * light.color / d) * material.color;
}
