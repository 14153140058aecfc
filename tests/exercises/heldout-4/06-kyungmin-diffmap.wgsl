// expect: fail the texel multiplies only the diffuse term (a 'diffuse map'); ambient and specular use the bare colour
// mistake on line 17: should be return (ambient + diffuse + specular) * base;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let base = texel(fragment.uv) * material.color;                  // 텍스처 ⊙ 재질 색
    let ambient = material.ka * light.ambient;
    let diffuse = light.color / d * material.kd * max(dot(n, l), 0.0);
    let specular = light.color / d * material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    // 텍스처는 산란반사 색 (diffuse map)
    return (ambient + specular) * material.color + diffuse * base;
}
