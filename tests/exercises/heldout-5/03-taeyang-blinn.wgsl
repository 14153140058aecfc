// expect: fail the specular term uses Blinn's half vector (N·H) instead of the lecture's V·R
// mistake on line 12: should be let specAngle = max(dot(viewDir, reflect(-toLight, norm)), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let toLight = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let lambert = max(dot(norm, toLight), 0.0);
    // 하프 벡터 (블린-퐁이 더 빠르다고 해서)
    let halfway = normalize(toLight + viewDir);
    let specAngle = max(dot(norm, halfway), 0.0);
    let specular = material.ks * pow(specAngle, material.shininess) * light.color;
    let diffuse = material.kd * lambert * light.color;
    let ambient = material.ka * light.ambient;
    return (ambient + diffuse + specular) * material.color;
}
