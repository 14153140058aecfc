// expect: fail the specular term is added after the colour product, so it is not multiplied by C
// mistake on line 14: should be return (ambient + diffuse + specular) * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color;
    let spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let specular = material.ks * spec * light.color;
    return (ambient + diffuse) * material.color + specular;
}
