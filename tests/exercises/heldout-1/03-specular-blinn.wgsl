// expect: fail blinn
// Used the Blinn-Phong half vector (N.H) from another tutorial instead of the lecture's V.R.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let H = normalize(L + V);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(N, H), 0.0), material.shininess) * light.color;
    return (ambient + diffuse + specular) * material.color;
}
