// expect: fail constant-linear-quadratic attenuation 1/(1+0.09d+0.032d²) used instead of 1/d
// mistake on line 11: should be let attenuation = 1.0 / dist;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(vertex.normal);
    let lightDir = normalize(light.position - vertex.position);
    let viewDir = normalize(vertex.view_position - vertex.position);
    let reflectDir = reflect(-lightDir, norm);
    let dist = length(light.position - vertex.position);
    let attenuation = 1.0 / (1.0 + 0.09 * dist + 0.032 * dist * dist);
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0);
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let result = material.ka * light.ambient + light.color * attenuation * (diffuse + specular);
    return result * material.color;
}
