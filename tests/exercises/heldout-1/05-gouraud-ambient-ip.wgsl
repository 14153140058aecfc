// expect: fail ambient
// Ambient term written as Ka*Ip (lightColor) instead of Ka*Ia.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(v: Fragment, l: Light, m: Material) -> vec3<f32> {
    let to_l = l.position - v.position;
    let d = length(to_l);
    let nrm = normalize(v.normal);
    let dir = normalize(to_l);
    let eye = normalize(v.view_position - v.position);
    let refl = reflect(-dir, nrm);
    let amb = m.ka * l.color;
    let lit = m.kd * max(dot(nrm, dir), 0.0) + m.ks * pow(max(dot(eye, refl), 0.0), m.shininess);
    return (amb + l.color / d * lit) * m.color;
}
