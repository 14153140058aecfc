// expect: pass
// Exercise 4: helper functions for the diffuse and specular factors.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn diffuse_term(n: vec3<f32>, l: vec3<f32>) -> f32 {
    return max(dot(n, l), 0.0);
}

fn specular_term(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, shininess: f32) -> f32 {
    let r = reflect(-l, n);
    return pow(max(dot(v, r), 0.0), shininess);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let n = normalize(fragment.normal);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let direct = material.kd * diffuse_term(n, l) + material.ks * specular_term(n, l, v, material.shininess);
    let intensity = material.ka * light.ambient + light.color / d * direct;
    return intensity * material.color;
}
