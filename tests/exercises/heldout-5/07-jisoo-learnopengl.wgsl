// expect: pass
// LearnOpenGL-style spotlight: theta = dot(lightDir, normalize(-light.direction)), epsilon = cos_inner − cos_outer
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightVec = light.position - fragment.position;
    let dist = length(lightVec);
    let lightDir = lightVec / dist;
    // 스포트라이트 원뿔 (부드러운 가장자리)
    let theta = dot(lightDir, normalize(-light.direction));
    let epsilon = light.cos_inner - light.cos_outer;
    let intensity = clamp((theta - light.cos_outer) / epsilon, 0.0, 1.0);
    let ambient = material.ka * light.ambient;
    let diff = max(dot(norm, lightDir), 0.0);
    let diffuse = material.kd * diff * light.color;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let specular = material.ks * spec * light.color;
    return (ambient + (diffuse + specular) * intensity / dist) * material.color;
}
