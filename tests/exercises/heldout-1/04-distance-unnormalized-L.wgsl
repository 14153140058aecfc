// expect: fail light
// Reused the raw vector to the light as L without normalizing it (it is only used for d as well).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let L = light.position - fragment.position;
    let d = length(L);
    let N = normalize(fragment.normal);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (ambient + light.color / d * (diffuse + specular)) * material.color;
}
