// expect: fail the material colour is left out: C is the texel alone instead of texel ⊙ colour
// mistake on line 17: should be return I * texel(fragment.uv) * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let lightVector = light.position - fragment.position;
    let d = length(lightVector);
    let lightDir = lightVector / d;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / d;
    let I = ambient + diffuse + specular;
    // 텍스처 색을 물체 색으로 사용
    return I * texel(fragment.uv);
}
