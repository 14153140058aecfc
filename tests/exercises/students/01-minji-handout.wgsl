// expect: pass
// Minji copies the handout's two lines: ambient = Ka*Ia, then result = ambient * objectColor.
#import phong_lab::exercise::{Fragment, Light, Material}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 주변광 = Ka * Ia
    let ambient = material.ka * light.ambient;
    let result = ambient * material.color;
    return result;
}
