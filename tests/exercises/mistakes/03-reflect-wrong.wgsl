// expect: fail reflect
// A usual mistake.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambient = material.ka * light.ambient;
    let normalVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(lightDir, normalVector);
    let specularLight = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let specular = material.ks * specularLight * light.color;
    return (ambient + diffuse + specular) * material.color;
}
