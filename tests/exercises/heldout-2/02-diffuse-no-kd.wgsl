// expect: fail diffuse
// Forgot Kd on the diffuse term (only the handout's listing lines, no coefficient).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let diffuse = max(dot(norm, lightDir), 0.0) * light.color;
    return (material.ka * light.ambient + diffuse) * material.color;
}
