// expect: fail R is reflected about the raw, unnormalized normal (the normal is normalized only for the diffuse term)
// mistake on line 8: should be let reflectDir = reflect(-lightDir, normalize(fragment.normal));
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, fragment.normal);
    let norm = normalize(fragment.normal);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color;
    return (ambient + diffuse + specular) * material.color;
}
