// expect: pass
// Exercise 6: C from a helper, texel(uv) times objectColor.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn base_color(fragment: Fragment, material: Material) -> vec3<f32> {
    return texel(fragment.uv) * material.color;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let C = base_color(fragment, material);
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = normalize(toLight);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = material.ka * light.ambient + (light.color / d) * (diffuse + specular);
    return I * C;
}
