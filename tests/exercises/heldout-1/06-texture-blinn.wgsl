// expect: fail blinn
// Textured correctly, but the highlight uses the half vector: pow(max(N.H, 0), n).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let N = normalize(fragment.normal);
    let L = normalize(toLight);
    let V = normalize(fragment.view_position - fragment.position);
    let halfway = normalize(L + V);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(N, halfway), 0.0), material.shininess);
    let C = texel(fragment.uv) * material.color;
    return (ambient + light.color / d * (diffuse + specular)) * C;
}
