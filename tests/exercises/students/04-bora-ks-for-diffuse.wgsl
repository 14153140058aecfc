// expect: fail diffuse
// Bora mixes up the coefficients and scales the diffuse term by Ks instead of Kd.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let nn = normalize(fragment.normal);
    let ll = normalize(light.position - fragment.position);
    let vv = normalize(fragment.view_position - fragment.position);
    let rr = reflect(-ll, nn);
    let geori = length(light.position - fragment.position);

    // 난반사 계수
    let nanbansa = material.ks * max(dot(nn, ll), 0.0);
    let jeongbansa = material.ks * pow(max(dot(vv, rr), 0.0), material.shininess);
    let i = material.ka * light.ambient + (light.color / geori) * (nanbansa + jeongbansa);
    return i * material.color;
}
