// expect: fail LearnOpenGL's attenuation 1/(1 + 0.09·d + 0.032·d²) instead of 1/d
// mistake on line 10: should be let attenuation = 1.0 / distanceToLight;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightVec = light.position - fragment.position;
    let distanceToLight = length(lightVec);
    // 감쇠 (LearnOpenGL 표: 거리 50 기준 상수 kc, kl, kq)
    let attenuation = 1.0 / (1.0 + 0.09 * distanceToLight + 0.032 * (distanceToLight * distanceToLight));
    let lightDir = lightVec / distanceToLight;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color;
    return (ambient + (diffuse + specular) * attenuation) * material.color;
}
