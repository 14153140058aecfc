// expect: fail light
// Used lightPos as if it were a directional light's direction: L = normalize(light.position).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position);
    let diff = max(dot(N, L), 0.0);
    return (material.ka * light.ambient + material.kd * diff * light.color) * material.color;
}
