// expect: fail the shininess exponent is the listing's constant 128 instead of the material's shininess
// mistake on line 15: should be let specular = pow(vr, material.shininess) * material.ks * light.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 퐁 조명: 주변 + 산란 + 거울반사
fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVec = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVec);

    let ambient = light.ambient * material.ka;
    let diffuse = max(dot(normalVec, lightDir), 0.0) * material.kd * light.color;
    let vr = max(dot(viewDir, reflectDir), 0.0);
    let specular = pow(vr, 128.0) * material.ks * light.color; // 광택 계수 128
    return (ambient + diffuse + specular) * material.color;
}
