// expect: fail V is normalize(view_position): the camera's position used as a direction
// mistake on line 10: should be let viewDir = normalize(vertex.view_position - vertex.position);
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(vertex.normal);
    let lightVec = light.position - vertex.position;
    let dist = length(lightVec);
    let lightDir = lightVec / dist;
    let viewDir = normalize(vertex.view_position);          // 관찰자의 방향 (viewPos)
    let reflectDir = reflect(-lightDir, normalVector);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color / dist;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / dist;
    return (ambient + diffuse + specular) * material.color;
}
