// expect: pass
// Daeun follows the handout's listing: viewDir, reflect(-lightDir, N), max, pow(shininess), all times Ip, then times C.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);

    // 주변광
    let ambient = material.ka * light.ambient;
    // 난반사광
    let diffuseLight = max(dot(normVector, lightDir), 0.0);
    let diffuse = material.kd * diffuseLight * light.color;
    // 정반사광
    let reflectDir = reflect(-lightDir, normVector);
    var specularLight = max(dot(viewDir, reflectDir), 0.0);
    specularLight = pow(specularLight, material.shininess);
    let specular = material.ks * specularLight * light.color;

    return (ambient + diffuse + specular) * material.color;
}
