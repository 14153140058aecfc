// expect: fail light
// Subtracted the wrong way round: L points from the light to the surface.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightDir = normalize(fragment.position - light.position);
    let diff = max(dot(norm, lightDir), 0.0);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * diff * light.color;
    return (ambient + diffuse) * material.color;
}
