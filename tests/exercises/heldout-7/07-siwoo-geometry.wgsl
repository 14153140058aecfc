// expect: pass
// a struct of its own for the geometry, saturate() for the cone ramp, the cone and 1/d folded into one factor
#import phong_lab::exercise::{Fragment, Light, Material, texel}

struct Geometry {
    n: vec3<f32>,
    l: vec3<f32>,
    v: vec3<f32>,
    dist: f32,
}

fn geometry_of(frag: Fragment, light_pos: vec3<f32>) -> Geometry {
    let to_light = light_pos - frag.position;
    let dist = length(to_light);
    return Geometry(normalize(frag.normal), to_light / dist, normalize(frag.view_position - frag.position), dist);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let g = geometry_of(fragment, light.position);
    // cos θ = (-L)·D
    let cos_theta = -dot(g.l, light.direction);
    let ramp = saturate((cos_theta - light.cos_outer) / (light.cos_inner - light.cos_outer));
    let factor = ramp / g.dist;           // 원뿔 계수 * 1/d
    let r = reflect(-g.l, g.n);
    let kd_part = material.kd * max(dot(g.n, g.l), 0.0);
    let ks_part = material.ks * pow(max(dot(g.v, r), 0.0), material.shininess);
    let light_sum = material.ka * light.ambient + light.color * (factor * (kd_part + ks_part));
    return light_sum * material.color;
}
