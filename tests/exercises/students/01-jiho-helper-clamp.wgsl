// expect: pass
// Jiho puts the ambient term in a helper and clamps the final colour to 0..1 himself.
#import phong_lab::exercise::{
    Fragment,
    Light,
    Material
}

fn jubyeon(ka: f32, ia: vec3<f32>) -> vec3<f32> {
    return ka * ia;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let i = jubyeon(material.ka, light.ambient);
    let pixel = i * material.color;
    return clamp(pixel, vec3(0.0), vec3(1.0));
}
