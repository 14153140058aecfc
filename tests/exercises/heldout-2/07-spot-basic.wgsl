// expect: pass
// Exercise 4 with the linear cone factor on diffuse and specular.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let d = length(light.position - fragment.position);
    let cos_theta = dot(-L, light.direction);
    let spot = clamp((cos_theta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
    let I = material.ka * light.ambient
        + spot * (light.color / d) * (material.kd * max(dot(N, L), 0.0) + material.ks * pow(max(dot(V, R), 0.0), material.shininess));
    return I * material.color;
}
