// expect: fail the whole sum, the ambient term included, is divided by d
// mistake on line 16: should be let total = ambient + (diffuse + specular) / d;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let lv = light.position - fragment.position;
    let d = length(lv);
    let l = normalize(lv);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color;
    // 거리 d로 나눈다
    let total = (ambient + diffuse + specular) / d;
    return total * material.color;
}
