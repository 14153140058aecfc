// expect: fail shininess hard-coded to 32 instead of material.shininess
// mistake on line 11: should be let spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let diff = max(dot(norm, lightDir), 0.0);
    let spec = pow(max(dot(viewDir, reflectDir), 0.0), 32.0);
    let result = material.ka * light.ambient + (material.kd * diff + material.ks * spec) * light.color;
    return result * material.color;
}
