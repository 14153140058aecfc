// expect: fail cos_inner and cos_outer swapped in the cone factor
// mistake on line 13: should be let spot = clamp((theta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let dist = length(toLight);
    let lightDir = toLight / dist;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let theta = dot(-lightDir, light.direction);
    let spot = clamp((theta - light.cos_inner) / (light.cos_outer - light.cos_inner), 0.0, 1.0);
    let diff = material.kd * max(dot(norm, lightDir), 0.0);
    let spec = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let result = material.ka * light.ambient + spot * (light.color / dist) * (diff + spec);
    return result * material.color;
}
