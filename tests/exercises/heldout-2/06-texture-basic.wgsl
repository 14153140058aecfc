// expect: pass
// Exercise 4 with C = texel(uv) * objectColor multiplying the whole intensity.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let C = texel(fragment.uv) * material.color;
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let d = length(light.position - fragment.position);
    let I = material.ka * light.ambient
        + (light.color / d) * (material.kd * max(dot(N, L), 0.0) + material.ks * pow(max(dot(V, R), 0.0), material.shininess));
    return I * C;
}
