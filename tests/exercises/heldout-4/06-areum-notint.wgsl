// expect: fail C is the texel alone: the material colour is not multiplied in
// mistake on line 15: should be let objectColor = texel(fragment.uv) * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let lightDir = toLight / d;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / d;
    let objectColor = texel(fragment.uv);          // 텍스처가 객체의 색을 대신한다
    return (ambient + diffuse + specular) * objectColor;
}
