// expect: fail the interpolated normal is used without normalize
// mistake on line 7: should be let n = normalize(fragment.normal);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // N, L 준비
    let n = fragment.normal;
    let l = normalize(light.position - fragment.position);
    // 산란반사 = Kd * max(N·L, 0) * Ip
    let kd_term = material.kd * max(dot(n, l), 0.0);
    let ka_term = material.ka * light.ambient;
    return (ka_term + kd_term * light.color) * material.color;
}
