// expect: fail distance
// Pasted LearnOpenGL's point-light attenuation 1/(1 + 0.09d + 0.032d^2) instead of 1/d.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

const KC: f32 = 1.0;
const KL: f32 = 0.09;
const KQ: f32 = 0.032;

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let dist = length(light.position - fragment.position);
    let attenuation = 1.0 / (KC + KL * dist + KQ * dist * dist);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color * attenuation;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color * attenuation;
    return (ambient + diffuse + specular) * material.color;
}
