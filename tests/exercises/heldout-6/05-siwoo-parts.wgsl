// expect: pass
// per-vertex formula split into small helper functions for each term, Korean comments
#import phong_lab::exercise::{Fragment, Light, Material}

// 산란반사: max(N·L, 0)
fn lambert_term(n: vec3<f32>, l: vec3<f32>) -> f32 {
    return max(dot(n, l), 0.0);
}

// 거울반사: max(V·R, 0)^n
fn phong_term(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, shininess: f32) -> f32 {
    let r = reflect(-l, n);
    return pow(max(dot(v, r), 0.0), shininess);
}

// 고라우드 셰이딩: 조명 공식을 버텍스마다 계산한다
fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let to_light = light.position - vertex.position;
    let d = length(to_light);
    let l = normalize(to_light);
    let v = normalize(vertex.view_position - vertex.position);

    let ambient = material.ka * light.ambient;
    let direct = material.kd * lambert_term(n, l) + material.ks * phong_term(n, l, v, material.shininess);
    let intensity = ambient + light.color * (direct / d);
    return material.color * intensity;
}
