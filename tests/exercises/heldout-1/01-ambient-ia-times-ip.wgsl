// expect: fail ambient
// Read "ambientLight * lightColor" as Ka*Ia*Ip, multiplying the ambient light by the point light colour too.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambientLight = material.ka * light.ambient;
    let ambient = ambientLight * light.color;
    return ambient * material.color;
}
