// expect: fail the parentheses put Ka·Ia inside the division, so the ambient term is divided by d too
// mistake on line 14: should be let intensity = material.ka * light.ambient + (material.kd * diff * light.color + material.ks * spec * light.color) / d;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normal = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let lightDir = toLight / d;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normal);
    let diff = max(dot(normal, lightDir), 0.0);
    let spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let intensity = (material.ka * light.ambient + material.kd * diff * light.color + material.ks * spec * light.color) / d;
    return intensity * material.color;
}
