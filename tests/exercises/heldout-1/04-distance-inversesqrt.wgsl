// expect: pass
// Computes d with sqrt(dot) once and reuses it to normalize L; inverseSqrt for N and V.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(frag: Fragment, lamp: Light, mtl: Material) -> vec3<f32> {
    let to_light = lamp.position - frag.position;
    let d = sqrt(dot(to_light, to_light));
    let l = to_light / d;
    let n = frag.normal * inverseSqrt(dot(frag.normal, frag.normal));
    let to_eye = frag.view_position - frag.position;
    let v = to_eye * inverseSqrt(dot(to_eye, to_eye));
    let r = reflect(-l, n);
    var lit = mtl.kd * max(dot(n, l), 0.0);
    lit = lit + mtl.ks * pow(max(dot(v, r), 0.0), mtl.shininess);
    return (mtl.ka * lamp.ambient + lamp.color * lit / d) * mtl.color;
}
