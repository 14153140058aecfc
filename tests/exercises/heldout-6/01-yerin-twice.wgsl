// expect: fail Ka is applied twice: the helper already multiplies by ka and shade multiplies again
// mistake on line 12: should be return ambient_light(material.ka, light.ambient) * c;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// Ka·Ia
fn ambient_light(ka: f32, ia: vec3<f32>) -> vec3<f32> {
    return ka * ia;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let c = material.color;
    return material.ka * ambient_light(material.ka, light.ambient) * c;
}
