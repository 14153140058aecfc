// expect: fail blinn
// A usual mistake.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let lightDir = toLight / d;
    let ambient = material.ka * light.ambient;
    let diffuseLight = max(dot(normalVector, lightDir), 0.0);
    let diffuse = material.kd * diffuseLight * light.color / d;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let halfway = normalize(lightDir + viewDir);
    let specularLight = pow(max(dot(normalVector, halfway), 0.0), material.shininess);
    let specular = material.ks * specularLight * light.color / d;
    return (ambient + diffuse + specular) * material.color;
}
