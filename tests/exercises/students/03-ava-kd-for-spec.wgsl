// expect: fail specular
// Ava copy-pastes the diffuse line for the specular one and leaves material.kd where Ks belongs.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);

    let diffuse  = material.kd * max(dot(N, L), 0.0) * light.color;
    let specular = material.kd * pow(max(dot(V, R), 0.0), material.shininess) * light.color;
    let ambient  = material.ka * light.ambient;
    return (ambient + diffuse + specular) * material.color;
}
