// expect: fail texture
// LearnOpenGL "diffuse map" style: texel on ambient and diffuse, specular uses material.color only.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let diffuseMap = texel(fragment.uv);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let norm = normalize(fragment.normal);
    let lightDir = normalize(toLight);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let ambient = material.ka * light.ambient * diffuseMap;
    let diffuse = light.color / d * material.kd * max(dot(norm, lightDir), 0.0) * diffuseMap;
    let specular = light.color / d * material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    return (ambient + diffuse + specular) * material.color;
}
