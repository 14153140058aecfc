// expect: pass
// one return expression, the colour first and Ka·Ia in parentheses
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 실습 1: 주변 조명만 적용
fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    return material.color * (light.ambient * material.ka);
}
