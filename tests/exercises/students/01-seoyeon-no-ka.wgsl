// expect: fail ambient
// Seoyeon multiplies the ambient light by the colour but forgets the coefficient Ka.
#import phong_lab::exercise::{Fragment, Light, Material}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 주변광 * 물체 색
    let saek = material.color;
    let jubyeongwang = light.ambient;
    return jubyeongwang * saek;
}
