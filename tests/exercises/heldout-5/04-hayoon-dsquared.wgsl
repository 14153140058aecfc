// expect: fail the distance factor is 1/d² (divides by dot(toLight, toLight)) instead of 1/d
// mistake on line 9: should be let atten = 1.0 / length(toLight);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    let lightDir = normalize(toLight);
    // 거리에 따른 감쇠 (d*d를 dot으로)
    let atten = 1.0 / dot(toLight, toLight);
    let normalVector = normalize(fragment.normal);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color * atten;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color * atten;
    return (ambient + diffuse + specular) * material.color;
}
