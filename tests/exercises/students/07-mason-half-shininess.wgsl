// expect: fail shininess
// Mason halves the exponent, pow(V.R, n/2), thinking the lab's shininess values are "doubled".
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let lvec = light.position - fragment.position;
    let d = length(lvec);
    let l = lvec / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let exponent = material.shininess / 2.0;

    let cos_theta = dot(-l, light.direction);
    let f = clamp((cos_theta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);

    let dif = material.kd * max(dot(n, l), 0.0);
    let spe = material.ks * pow(max(dot(v, r), 0.0), exponent);
    return (material.ka * light.ambient + f * light.color * (dif + spe) / d) * material.color;
}
