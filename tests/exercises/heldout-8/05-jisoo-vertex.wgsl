// expect: pass
// per-vertex Phong with a helper for Kd·N·L + Ks·(R·V)^n, 1/d as a multiplied attenuation factor
#import phong_lab::exercise::{Fragment, Light, Material}

// 고라우드 셰이딩: 버텍스마다 조명 계산
fn lit(N: vec3<f32>, L: vec3<f32>, V: vec3<f32>, material: Material) -> f32 {
    let R = reflect(-L, N);
    let kd_term = material.kd * max(dot(N, L), 0.0);
    let ks_term = material.ks * pow(max(dot(R, V), 0.0), material.shininess);
    return kd_term + ks_term;
}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let offset = light.position - vertex.position;
    let atten = 1.0 / length(offset);
    let N = normalize(vertex.normal);
    let L = normalize(offset);
    let V = normalize(vertex.view_position - vertex.position);
    let color = material.color * (light.ambient * material.ka + light.color * (atten * lit(N, L, V, material)));
    return color;
}
