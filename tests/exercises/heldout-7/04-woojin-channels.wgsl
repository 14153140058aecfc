// expect: pass
// a for loop over the r, g, b channels, inverseSqrt for 1/d, if-branches instead of max
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let to_l = light.position - fragment.position;
    let inv_d = inverseSqrt(dot(to_l, to_l));   // 1/d
    let l = to_l * inv_d;
    let n = normalize(fragment.normal);
    let v = normalize(fragment.view_position - fragment.position);
    let ndl = dot(n, l);
    var kd_term = 0.0;
    var ks_term = 0.0;
    if (ndl > 0.0) {
        kd_term = material.kd * ndl;
    }
    // 거울반사는 V.R 만 본다
    let vdr = dot(v, reflect(-l, n));
    if (vdr > 0.0) {
        ks_term = material.ks * pow(vdr, material.shininess);
    }
    var out_color = vec3<f32>(0.0);
    for (var c = 0; c < 3; c++) {
        let lit = material.ka * light.ambient[c] + light.color[c] * inv_d * (kd_term + ks_term);
        out_color[c] = lit * material.color[c];
    }
    return out_color;
}
