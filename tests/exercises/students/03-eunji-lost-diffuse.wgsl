// expect: fail diffuse
// Eunji computes the diffuse term but, rewriting the sum for the specular term, leaves it out of the result.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color;
    // 정반사 추가
    let result = (ambient + specular) * material.color;
    return result;
}
