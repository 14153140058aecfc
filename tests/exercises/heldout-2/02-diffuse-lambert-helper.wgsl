// expect: pass
// Lambert helper returning the cosine; clamps the final colour to 0..1.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn lambert(n: vec3<f32>, l: vec3<f32>) -> f32 {
    return max(dot(normalize(n), normalize(l)), 0.0);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let cosine = lambert(fragment.normal, light.position - fragment.position);
    var i = material.ka * light.ambient;
    i += material.kd * cosine * light.color;
    return clamp(i * material.color, vec3(0.0), vec3(1.0));
}
