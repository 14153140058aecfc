// expect: fail cos θ is taken with L instead of −L, so the cone is turned around and the spot's lit area goes dark
// mistake on line 10: should be let theta = dot(-lightDir, light.direction);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let dist = length(toLight);
    let lightDir = toLight / dist;
    let theta = dot(lightDir, light.direction);
    let epsilon = light.cos_inner - light.cos_outer;
    let intensity = clamp((theta - light.cos_outer) / epsilon, 0.0, 1.0);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color / dist * intensity;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / dist * intensity;
    return (ambient + diffuse + specular) * material.color;
}
