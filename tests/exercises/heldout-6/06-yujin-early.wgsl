// expect: pass
// C computed first from the texel, a helper for the two light terms, if-branch that skips the highlight when V·R ≤ 0
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 광원의 직접광 (산란 + 거울), 아직 Ip/d 는 곱하지 않음
fn direct_light(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, material: Material) -> f32 {
    var sum = material.kd * max(dot(n, l), 0.0);
    let vr = dot(v, reflect(-l, n));
    if (vr > 0.0) {
        sum += material.ks * pow(vr, material.shininess);
    }
    return sum;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 텍스처 색 ⊙ 재질 색 = 객체의 색 C
    let base = texel(fragment.uv) * material.color;
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    var I = material.ka * light.ambient;
    I += light.color * direct_light(n, l, v, material) / d;
    return base * I;
}
