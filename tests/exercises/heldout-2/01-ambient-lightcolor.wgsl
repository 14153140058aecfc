// expect: fail ambient
// Read the handout's "ambientLight * lightColor" literally and used Ip (light.color) as the ambient light.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambientLight = material.ka;
    let ambient = ambientLight * light.color;
    return ambient * material.color;
}
