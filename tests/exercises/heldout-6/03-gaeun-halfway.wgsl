// expect: fail the specular term uses Blinn's N·H (halfway vector) instead of the lecture's V·R
// mistake on line 12: should be let specularLight = pow(max(dot(viewDir, reflect(-lightDir, normalVector)), 0.0), material.shininess);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color;
    // 거울반사: 하이라이트
    let specularLight = pow(max(dot(normalVector, normalize(lightDir + viewDir)), 0.0), material.shininess);
    let specular = material.ks * specularLight * light.color;
    return (ambient + diffuse + specular) * material.color;
}
