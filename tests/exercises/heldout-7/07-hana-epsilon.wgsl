// expect: fail the ramp's denominator is cos outer − cos inner, the wrong sign, so the lit cone goes dark
// mistake on line 14: should be let epsilon = light.cos_inner - light.cos_outer;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightVec = light.position - fragment.position;
    let dist = length(lightVec);
    let lightDir = lightVec / dist;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    // 부드러운 가장자리
    let theta = dot(-lightDir, light.direction);
    let epsilon = light.cos_outer - light.cos_inner;
    let intensity = clamp((theta - light.cos_outer) / epsilon, 0.0, 1.0);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color / dist * intensity;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / dist * intensity;
    return (ambient + diffuse + specular) * material.color;
}
