// expect: fail reflect(L, N) instead of reflect(-L, N): R points the wrong way
// mistake on line 12: should be let reflectDir = reflect(-lightDir, normalVector);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color;
    // 반사 방향
    let reflectDir = reflect(lightDir, normalVector);
    let spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let specular = material.ks * spec * light.color;
    return (ambient + diffuse + specular) * material.color;
}
