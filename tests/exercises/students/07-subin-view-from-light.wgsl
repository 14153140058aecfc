// expect: fail view
// Subin copy-pastes the light-direction line for the view direction and forgets to change it to the camera.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normal = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(light.position - fragment.position);
    let reflectDir = reflect(-lightDir, normal);
    let dist = length(light.position - fragment.position);

    let theta = dot(-lightDir, light.direction);
    let spot = clamp((theta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normal, lightDir), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color;
    return (ambient + spot * (diffuse + specular) / dist) * material.color;
}
