// expect: fail ambient
// Forgot the ambient coefficient Ka: Ia times C only.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 주변광 = 주변 조명 * 물체 색
    return light.ambient * material.color;
}
