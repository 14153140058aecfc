// expect: fail Ka is hard-coded as 0.5 (the first listing's value) instead of the material's ka
// mistake on line 7: should be let ka = material.ka;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 주변 조명 계수: 0.0 ≤ ambientLight ≤ 1.0
    let ka = 0.5;
    let ambient = ka * light.ambient;
    return ambient * material.color;
}
