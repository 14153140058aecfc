// expect: pass
// Doyoon keeps the geometry in a struct, uses inverseSqrt for 1/d, and clamps the final pixel.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

struct Vecs {
    n: vec3<f32>,
    l: vec3<f32>,
    v: vec3<f32>,
    inv_d: f32,
}

fn vecs(f: Fragment, lp: vec3<f32>) -> Vecs {
    let dl = lp - f.position;
    let inv = inverseSqrt(dot(dl, dl));
    return Vecs(normalize(f.normal), dl * inv, normalize(f.view_position - f.position), inv);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let g = vecs(fragment, light.position);
    let r = reflect(-g.l, g.n);

    // 원뿔 감쇠
    let cos_t = dot(-g.l, light.direction);
    let spot = clamp((cos_t - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);

    let jubyeon = material.ka * light.ambient;
    let nanbansa = material.kd * max(dot(g.n, g.l), 0.0) * light.color * g.inv_d * spot;
    let jeongbansa = material.ks * pow(max(dot(g.v, r), 0.0), material.shininess) * light.color * g.inv_d * spot;
    return clamp((jubyeon + nanbansa + jeongbansa) * material.color, vec3(0.0), vec3(1.0));
}
