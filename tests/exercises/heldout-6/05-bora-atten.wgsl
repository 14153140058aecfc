// expect: fail the distance factor uses LearnOpenGL's attenuation 1/(1 + 0.09d + 0.032d²) instead of 1/d
// mistake on line 11: should be let attenuation = 1.0 / d;
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(vertex.normal);
    let lightVec = light.position - vertex.position;
    let d = length(lightVec);
    let lightDir = lightVec / d;
    // 거리 감쇠
    let attenuation = 1.0 / (1.0 + 0.09 * d + 0.032 * d * d);
    let viewDir = normalize(vertex.view_position - vertex.position);
    let reflectDir = reflect(-lightDir, norm);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color * attenuation;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color * attenuation;
    return (ambient + diffuse + specular) * material.color;
}
