// expect: fail specular
// Used LearnOpenGL's specularStrength = 0.5 instead of the material's Ks.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

const SPECULAR_STRENGTH: f32 = 0.5;

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color;
    let specular = SPECULAR_STRENGTH * spec * light.color;
    return (ambient + diffuse + specular) * material.color;
}
