// expect: fail color
// Dongwook thinks the colour is stored BGR like in an old image library and swizzles C.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 색상 채널 순서 맞추기 (BGR)
    let c = material.color.bgr;
    return material.ka * light.ambient * c;
}
