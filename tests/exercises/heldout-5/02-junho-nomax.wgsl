// expect: fail N·L is not clamped with max(·, 0), so the side away from the light gets negative light
// mistake on line 10: should be let ndotl = max(dot(n, l), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 실습: 주변 + 산란반사
fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    // 램버트 코사인 법칙: cos = N·L
    let ndotl = dot(n, l);
    let ia = material.ka * light.ambient;
    let id = material.kd * ndotl * light.color;
    return (ia + id) * material.color;
}
