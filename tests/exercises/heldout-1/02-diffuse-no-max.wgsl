// expect: fail max
// Left out the max(., 0): the back side goes darker than the ambient term.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let ndotl = dot(n, l);
    return (material.ka * light.ambient + material.kd * ndotl * light.color) * material.color;
}
