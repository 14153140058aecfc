// expect: fail 1/d² (inverse-square) attenuation instead of the lecture's 1/d
// mistake on line 9: should be let attenuation = 1.0 / dist;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let dist = length(toLight);
    let attenuation = 1.0 / (dist * dist);    // 빛의 세기는 거리의 제곱에 반비례
    let lightDir = toLight / dist;
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color * attenuation;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let specularLight = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let specular = material.ks * specularLight * light.color * attenuation;
    return (ambient + diffuse + specular) * material.color;
}
