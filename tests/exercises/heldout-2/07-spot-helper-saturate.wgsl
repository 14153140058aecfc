// expect: pass
// Spot factor in its own function using saturate(); the final pixel clamped.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn spot_factor(l: vec3<f32>, light: Light) -> f32 {
    let theta = dot(-l, light.direction);
    let epsilon = light.cos_inner - light.cos_outer;
    return saturate((theta - light.cos_outer) / epsilon);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let lightDir = normalize(light.position - fragment.position);
    let norm = normalize(fragment.normal);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let attenuation = 1.0 / length(light.position - fragment.position);
    let intensity = spot_factor(lightDir, light);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color * attenuation * intensity;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color * attenuation * intensity;
    return clamp((ambient + diffuse + specular) * material.color, vec3(0.0), vec3(1.0));
}
