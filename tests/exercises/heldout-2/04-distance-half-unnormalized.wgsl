// expect: fail blinn
// Blinn-style highlight with an unnormalized half vector, dot(N, L + V)^n.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let d = length(light.position - fragment.position);
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let h = l + v;
    let spec = pow(max(dot(n, h), 0.0), material.shininess);
    let I = material.ka * light.ambient + light.color / d * (material.kd * max(dot(n, l), 0.0) + material.ks * spec);
    return I * material.color;
}
