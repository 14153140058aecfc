// expect: pass
// Split into helper functions with Korean comments; same formula per vertex.
#import phong_lab::exercise::{Fragment, Light, Material}

// 난반사 계수 * max(N·L, 0)
fn diffuse_part(n: vec3<f32>, l: vec3<f32>, kd: f32) -> f32 {
    return kd * max(dot(n, l), 0.0);
}

// 정반사 계수 * max(V·R, 0)^n
fn specular_part(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, ks: f32, shin: f32) -> f32 {
    let r = reflect(-l, n);
    return ks * pow(max(dot(v, r), 0.0), shin);
}

fn vertex_color(vtx: Fragment, lgt: Light, mat: Material) -> vec3<f32> {
    let n = normalize(vtx.normal);
    let l = normalize(lgt.position - vtx.position);
    let v = normalize(vtx.view_position - vtx.position);
    let d = distance(lgt.position, vtx.position);      // 광원까지 거리
    let ip_over_d = lgt.color / d;
    let i = mat.ka * lgt.ambient
          + ip_over_d * (diffuse_part(n, l, mat.kd) + specular_part(n, l, v, mat.ks, mat.shininess));
    return i * mat.color;                               // 재질의 색
}
