// expect: pass
// C = texel ⊙ colour multiplied into each term separately, then the terms summed
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 텍스처 색 * 재질 색 = C
    let base = material.color * texel(fragment.uv);
    let n = normalize(fragment.normal);
    let d = length(light.position - fragment.position);
    let l = (light.position - fragment.position) / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let ambient = material.ka * light.ambient * base;
    let diffuse = (material.kd * max(dot(n, l), 0.0) / d) * light.color * base;
    let specular = (material.ks * pow(max(dot(v, r), 0.0), material.shininess) / d) * light.color * base;
    return ambient + diffuse + specular;
}
