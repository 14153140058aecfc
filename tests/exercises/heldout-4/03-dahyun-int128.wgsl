// expect: fail shininess hard-coded as the listing's int 128 instead of material.shininess
// mistake on line 13: should be let shininess = material.shininess;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambientLight = material.ka;                             // 주변 조명 계수
    let ambient = ambientLight * light.ambient;                 // 주변 조명 값
    let normalVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let diffuseLight = max(dot(normalVector, lightDir), 0.0);
    let diffuse = material.kd * diffuseLight * light.color;
    // 광택 계수
    let shininess: i32 = 128;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    var specularLight = max(dot(viewDir, reflectDir), 0.0);
    specularLight = pow(specularLight, f32(shininess));         // shininess 승
    let specular = material.ks * specularLight * light.color;
    return (ambient + diffuse + specular) * material.color;
}
