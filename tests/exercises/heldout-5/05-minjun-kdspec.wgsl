// expect: fail the specular term is scaled by Kd instead of Ks (copied from the diffuse line)
// mistake on line 13: should be let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / dist;
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(vertex.normal);
    let lightVec = light.position - vertex.position;
    let dist = length(lightVec);
    let lightDir = normalize(lightVec);
    let viewDir = normalize(vertex.view_position - vertex.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color / dist;
    let specular = material.kd * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / dist;
    let ambient = material.ka * light.ambient;
    return (ambient + diffuse + specular) * material.color;
}
