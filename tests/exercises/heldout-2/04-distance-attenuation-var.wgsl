// expect: pass
// Uses distance() and an attenuation variable applied to diffuse and specular separately.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let attenuation = 1.0 / distance(light.position, fragment.position);
    let norm = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);

    let ambient = material.ka * light.ambient;
    var diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color;
    var specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color;
    diffuse *= attenuation;
    specular *= attenuation;
    return clamp((ambient + diffuse + specular) * material.color, vec3(0.0), vec3(1.0));
}
