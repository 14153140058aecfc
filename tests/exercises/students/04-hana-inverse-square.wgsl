// expect: fail distance
// Hana uses the physics inverse-square law, Ip/d^2, instead of the lecture's Ip/d.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let lv = light.position - fragment.position;
    let l = normalize(lv);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    // 빛의 세기는 거리의 제곱에 반비례
    let atten = 1.0 / dot(lv, lv);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color * atten;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color * atten;
    return (ambient + diffuse + specular) * material.color;
}
