// expect: fail reflect is given L instead of −L, so R points into the surface and the highlight lands in the wrong place
// mistake on line 11: should be let reflectDir = reflect(-lightDir, norm);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color;
    let reflectDir = reflect(lightDir, norm);
    let spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let specular = material.ks * spec * light.color;
    return (ambient + diffuse + specular) * material.color;
}
