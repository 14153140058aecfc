// expect: pass
// a helper function for Ka·Ia, Korean comments, the colour product written out per channel
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 주변 조명값: Ka * Ia
fn ambient_term(ka: f32, ia: vec3<f32>) -> vec3<f32> {
    return ia * ka;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let amb = ambient_term(material.ka, light.ambient);
    // 객체의 색과 성분별로 곱한다
    return vec3<f32>(amb.r * material.color.r, amb.g * material.color.g, amb.b * material.color.b);
}
