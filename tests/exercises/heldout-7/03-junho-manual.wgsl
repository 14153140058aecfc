// expect: pass
// R written out as 2(N·L)N − L, inverseSqrt for the normal, one += accumulator, Korean comments
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 법선 정규화 (inverseSqrt 사용)
    let nn = fragment.normal * inverseSqrt(dot(fragment.normal, fragment.normal));
    let ll = normalize(light.position - fragment.position);
    let vv = normalize(fragment.view_position - fragment.position);
    let n_dot_l = dot(nn, ll);
    // 반사 벡터 R = 2(N.L)N - L  (reflect(-L, N)와 같다)
    let rr = 2.0 * n_dot_l * nn - ll;
    var intensity = material.ka * light.ambient;
    intensity += material.kd * max(n_dot_l, 0.0) * light.color;
    intensity += material.ks * pow(max(dot(vv, rr), 0.0), material.shininess) * light.color;
    return intensity * material.color;
}
