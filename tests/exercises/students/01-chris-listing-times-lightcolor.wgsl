// expect: fail ambient
// Chris follows "ambientLight * lightColor" literally and multiplies Ia by Ip as well.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambientLight = material.ka * light.ambient;
    let lightColor = light.color;
    let ambient = ambientLight * lightColor;
    let result = ambient * material.color;
    return result;
}
