// expect: fail cone
// Ivy swaps cos_inner and cos_outer in the cone factor, so the inside of the cone goes dark.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn spot_factor(cos_theta: f32, inner: f32, outer: f32) -> f32 {
    return clamp((cos_theta - inner) / (outer - inner), 0.0, 1.0);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = toLight / d;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);

    let k = spot_factor(dot(-L, light.direction), light.cos_inner, light.cos_outer);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess) * light.color / d;
    return (ambient + k * (diffuse + specular)) * material.color;
}
