// expect: pass
// R written out as 2(N·L)N − L in a helper, clamp(·, 0, 1) instead of max, terms added into a var
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 반사 벡터 R = 2(N·L)N − L  (L은 표면에서 광원을 향하는 단위 벡터)
fn reflect_about(l: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    return 2.0 * dot(n, l) * n - l;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect_about(l, n);

    var i = material.ka * light.ambient;
    i += material.kd * clamp(dot(n, l), 0.0, 1.0) * light.color;
    let vr = clamp(dot(v, r), 0.0, 1.0);
    i += material.ks * pow(vr, material.shininess) * light.color;
    return i * material.color;
}
