// expect: pass
// Attenuation in its own helper using the distance() builtin; Korean comments.
#import phong_lab::exercise::{Fragment, Light, Material}

// 거리에 반비례하는 감쇠 (1/d)
fn attenuation(p: vec3<f32>, light_pos: vec3<f32>) -> f32 {
    return 1.0 / distance(light_pos, p);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let att = attenuation(fragment.position, light.position);

    let ambient = material.ka * light.ambient;                                              // 주변광
    let diffuse = att * material.kd * max(dot(n, l), 0.0) * light.color;                    // 난반사
    let specular = att * material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color; // 정반사
    return (ambient + diffuse + specular) * material.color;
}
