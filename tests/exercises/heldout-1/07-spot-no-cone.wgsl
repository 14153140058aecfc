// expect: fail cone
// Computed the cone factor but forgot to multiply it in: a plain point light.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let N = normalize(fragment.normal);
    let L = normalize(toLight);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let cosTheta = dot(-L, light.direction);
    let factor = clamp((cosTheta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
    return (ambient + light.color / d * (diffuse + specular)) * material.color;
}
