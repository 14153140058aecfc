// expect: fail the specular term uses Blinn's half vector (N·H) instead of the lecture's V·R
// mistake on line 13: should be let specAngle = max(dot(v, reflect(-l, n)), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let ambient = material.ka * light.ambient;
    let lambert = max(dot(n, l), 0.0);
    let diffuse = material.kd * lambert * light.color;
    let h = normalize(l + v);
    let specAngle = max(dot(n, h), 0.0);
    let specular = material.ks * pow(specAngle, material.shininess) * light.color;
    return (ambient + diffuse + specular) * material.color;
}
