// expect: fail d is the distance to the camera instead of the distance to the light
// mistake on line 8: should be let d = length(light.position - fragment.position);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normal = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let d = length(fragment.view_position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normal);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normal, lightDir), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / d;
    return (ambient + diffuse + specular) * material.color;
}
