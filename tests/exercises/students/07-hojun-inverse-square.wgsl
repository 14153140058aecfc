// expect: fail distance
// Hojun's cone is right, but he attenuates the spot with 1/d^2 instead of 1/d.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let lv = light.position - fragment.position;
    let d = length(lv);
    let l = lv / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);

    let cone = clamp((dot(-l, light.direction) - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
    // 거리 감쇠
    let atten = 1.0 / (d * d);

    let direct = material.kd * max(dot(n, l), 0.0) + material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (material.ka * light.ambient + cone * atten * light.color * direct) * material.color;
}
