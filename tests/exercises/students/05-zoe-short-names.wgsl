// expect: pass
// Zoe renames the parameters, uses clamp(x, 0, 1) for the max and a hand-written reflection.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(v: Fragment, lt: Light, m: Material) -> vec3<f32> {
    let n = normalize(v.normal);
    let dl = lt.position - v.position;
    let d = length(dl);
    let l = dl / d;
    let e = normalize(v.view_position - v.position);
    let r = 2.0 * dot(n, l) * n - l;

    let kd = m.kd * clamp(dot(n, l), 0.0, 1.0);
    let ks = m.ks * pow(clamp(dot(e, r), 0.0, 1.0), m.shininess);
    return (m.ka * lt.ambient + lt.color / d * (kd + ks)) * m.color;
}
