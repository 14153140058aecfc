// expect: fail normal
// Normalized N for the diffuse term but reflected about the raw fragment.normal.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, fragment.normal);
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess) * light.color;
    return (material.ka * light.ambient + diffuse + specular) * material.color;
}
