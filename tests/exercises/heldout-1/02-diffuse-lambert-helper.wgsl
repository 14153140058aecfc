// expect: pass
// Helper functions, normalization by hand with inverseSqrt, Korean comments.
#import phong_lab::exercise::{Fragment, Light, Material}

// 단위 벡터로 만들기
fn unit_vec(v: vec3<f32>) -> vec3<f32> {
    return v * inverseSqrt(dot(v, v));
}

// 램버트 코사인 법칙
fn lambert(n: vec3<f32>, l: vec3<f32>) -> f32 {
    return max(dot(n, l), 0.0);
}

fn shade(f: Fragment, li: Light, m: Material) -> vec3<f32> {
    let n = unit_vec(f.normal);
    let l = unit_vec(li.position - f.position);
    let ia = m.ka * li.ambient;                  // 주변광
    let id = m.kd * lambert(n, l) * li.color;    // 난반사
    return (ia + id) * m.color;
}
