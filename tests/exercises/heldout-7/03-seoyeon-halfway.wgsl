// expect: fail Blinn's N·H is used where the lecture asks for V·R
// mistake on line 13: should be let specular = material.ks * pow(max(dot(v, reflect(-l, n)), 0.0), material.shininess) * light.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    // 하프 벡터 (더 빠르다고 해서)
    let h = normalize(l + v);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(n, h), 0.0), material.shininess) * light.color;
    return (ambient + diffuse + specular) * material.color;
}
