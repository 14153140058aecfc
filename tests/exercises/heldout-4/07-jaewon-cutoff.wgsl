// expect: fail the cone's numerator subtracts cos inner instead of cos outer (LearnOpenGL's cutOff/outerCutOff mixed up)
// mistake on line 13: should be let spotIntensity = clamp((theta - light.cos_outer) / epsilon, 0.0, 1.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightVec = light.position - fragment.position;
    let distance_l = length(lightVec);
    let lightDir = lightVec / distance_l;
    // LearnOpenGL 방식: theta, epsilon = cutOff - outerCutOff
    let theta = dot(lightDir, -light.direction);
    let epsilon = light.cos_inner - light.cos_outer;
    let spotIntensity = clamp((theta - light.cos_inner) / epsilon, 0.0, 1.0);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color;
    return (ambient + (diffuse + specular) * spotIntensity / distance_l) * material.color;
}
