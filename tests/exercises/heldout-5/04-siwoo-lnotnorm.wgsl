// expect: fail L is the raw vector to the light, never normalized
// mistake on line 8: should be let lightDir = normalize(lightVec);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let lightVec = light.position - fragment.position;
    let d = length(lightVec);
    let lightDir = lightVec;
    let norm = normalize(fragment.normal);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    // 산란반사, 거울반사 (Ip / d)
    let diff = material.kd * max(dot(norm, lightDir), 0.0);
    let spec = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let ambient = material.ka * light.ambient;
    return (ambient + light.color / d * (diff + spec)) * material.color;
}
