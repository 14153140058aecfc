// expect: fail divides by d squared instead of d
// mistake on line 11: should be let attenuation = 1.0 / dist;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let dist = distance(light.position, fragment.position);
    let attenuation = 1.0 / (dist * dist);
    let diff = material.kd * max(dot(norm, lightDir), 0.0);
    let spec = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let I = material.ka * light.ambient + light.color * attenuation * (diff + spec);
    return I * material.color;
}
