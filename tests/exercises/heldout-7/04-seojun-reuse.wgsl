// expect: fail d is taken as the length of the already normalized light direction, so it is always 1
// mistake on line 7: should be let d = length(light.position - fragment.position);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let lightDir = normalize(light.position - fragment.position);
    let d = length(lightDir);
    let normalVector = normalize(fragment.normal);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / d;
    return (ambient + diffuse + specular) * material.color;
}
