// expect: fail light vector L not normalized
// mistake on line 7: should be let toLight = normalize(light.position - fragment.position);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let ndotl = max(dot(N, toLight), 0.0);
    let I = material.ka * light.ambient + material.kd * ndotl * light.color;
    return I * material.color;
}
