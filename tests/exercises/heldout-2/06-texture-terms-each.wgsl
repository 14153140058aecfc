// expect: pass
// Multiplies the textured colour into each of the three terms separately (same result as I·C).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let tex = texel(fragment.uv);
    let objectColor = tex * material.color;
    let norm = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, norm);
    let att = 1.0 / length(light.position - fragment.position);
    let ambient = material.ka * light.ambient * objectColor;
    let diffuse = material.kd * max(dot(norm, lightDir), 0.0) * light.color * att * objectColor;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color * att * objectColor;
    return ambient + diffuse + specular;
}
