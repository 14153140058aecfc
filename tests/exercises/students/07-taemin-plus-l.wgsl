// expect: fail cone
// Taemin takes cos(theta) = dot(L, D), with L pointing to the light, instead of dot(-L, D).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let d = distance(fragment.position, light.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);

    let theta = dot(l, light.direction);
    let spot = clamp((theta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);

    var I = material.ka * light.ambient;
    I += spot * material.kd * max(dot(n, l), 0.0) * light.color / d;
    I += spot * material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color / d;
    return I * material.color;
}
