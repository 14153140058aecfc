// expect: fail the light falls off as 1/d² instead of the lecture's 1/d
// mistake on line 9: should be let attenuation = 1.0 / d;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let attenuation = 1.0 / (d * d);
    let lightDir = normalize(toLight);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color * attenuation;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color * attenuation;
    return (ambient + diffuse + specular) * material.color;
}
