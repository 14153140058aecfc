// expect: fail ambient term uses objectColor alone instead of texel(uv) times objectColor
// mistake on line 12: should be let ambient = material.ka * light.ambient * diffuseColor;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let diffuseColor = texel(fragment.uv) * material.color;
    let norm = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let dist = length(light.position - fragment.position);
    let ambient = material.ka * light.ambient * material.color;
    let diffuse = light.color / dist * material.kd * max(dot(norm, lightDir), 0.0) * diffuseColor;
    let specular = light.color / dist * material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * diffuseColor;
    return ambient + diffuse + specular;
}
