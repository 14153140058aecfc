// expect: pass
// its own Terms struct built in a helper, 1/d and L from one inverseSqrt, R as -reflect(L, N)
#import phong_lab::exercise::{Fragment, Light, Material, texel}

struct Terms {
    inv_d: f32,     // 1/d
    lambert: f32,   // max(N·L, 0)
    phong: f32,     // max(V·R, 0)^n
}

fn terms_at(fragment: Fragment, light: Light, shininess: f32) -> Terms {
    let n = normalize(fragment.normal);
    let to_l = light.position - fragment.position;
    let inv_d = inverseSqrt(dot(to_l, to_l));
    let l = to_l * inv_d;
    let to_eye = fragment.view_position - fragment.position;
    let v = to_eye / length(to_eye);
    // -reflect(L, N) = 2(N·L)N − L = reflect(-L, N)
    let r = -reflect(l, n);
    return Terms(inv_d, max(dot(n, l), 0.0), pow(max(dot(v, r), 0.0), shininess));
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let t = terms_at(fragment, light, material.shininess);
    let ip_over_d = light.color * t.inv_d;
    let intensity = material.ka * light.ambient
        + ip_over_d * (material.kd * t.lambert + material.ks * t.phong);
    return intensity * material.color;
}
