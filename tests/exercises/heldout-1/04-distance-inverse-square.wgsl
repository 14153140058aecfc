// expect: fail distance
// "Physically correct" inverse-square falloff 1/d^2 instead of the lecture's 1/d.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let N = normalize(fragment.normal);
    let L = normalize(toLight);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let att = 1.0 / (d * d);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (ambient + att * light.color * (diffuse + specular)) * material.color;
}
