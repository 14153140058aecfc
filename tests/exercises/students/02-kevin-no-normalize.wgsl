// expect: fail normal
// Kevin assumes the interpolated normal is already unit length and uses fragment.normal as is.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = fragment.normal; // the mesh normals are unit vectors anyway
    let L = normalize(light.position - fragment.position);
    let ndotl = max(dot(N, L), 0.0);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * ndotl * light.color;
    return (ambient + diffuse) * material.color;
}
