// expect: fail color
// Operator precedence slip: only the ambient term is multiplied by the object colour.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let diff = max(dot(N, L), 0.0);
    return material.ka * light.ambient * material.color + material.kd * diff * light.color;
}
