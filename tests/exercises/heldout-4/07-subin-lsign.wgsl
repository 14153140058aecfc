// expect: fail cos θ uses L instead of -L (the cone is aimed back at the light)
// mistake on line 13: should be let cosTheta = dot(-lightDir, light.direction);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let lightDir = toLight / d;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    // 스포트라이트 방향과 조명 벡터의 각도
    let cosTheta = dot(lightDir, light.direction);
    let spot = clamp((cosTheta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color / d * spot;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / d * spot;
    return (ambient + diffuse + specular) * material.color;
}
