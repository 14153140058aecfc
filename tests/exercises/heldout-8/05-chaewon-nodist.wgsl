// expect: fail the specular term is not divided by d; only the diffuse term is
// mistake on line 14: should be let specular = light.color * material.ks * specAmount / dist;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normal = normalize(vertex.normal);
    let lightVec = light.position - vertex.position;
    let dist = length(lightVec);
    let lightDir = normalize(lightVec);
    let viewDir = normalize(vertex.view_position - vertex.position);
    let ambient = light.ambient * material.ka;
    let diffuse = light.color * material.kd * max(dot(normal, lightDir), 0.0) / dist;
    let specAmount = pow(max(dot(viewDir, reflect(-lightDir, normal)), 0.0), material.shininess);
    let specular = light.color * material.ks * specAmount;
    return (ambient + diffuse + specular) * material.color;
}
