// expect: fail light
// Subtracted in the wrong order: L = normalize(FragPos - lightPos), pointing away from the light.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let lightVec = fragment.position - light.position;
    let d = length(lightVec);
    let L = normalize(lightVec);
    let N = normalize(fragment.normal);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let I = material.ka * light.ambient
        + (light.color / d) * (material.kd * max(dot(N, L), 0.0) + material.ks * pow(max(dot(V, R), 0.0), material.shininess));
    return I * material.color;
}
