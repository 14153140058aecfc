// expect: pass
// Ethan sums Kd and Ks parts first, divides by d once, uses inverseSqrt for both L and d, and clamps.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let delta = light.position - fragment.position;
    let inv_d = inverseSqrt(dot(delta, delta)); // 1/d
    let l = delta * inv_d;
    let n = normalize(fragment.normal);
    let e = normalize(fragment.view_position - fragment.position);
    let r = 2.0 * dot(n, l) * n - l;

    let direct = material.kd * max(dot(n, l), 0.0)
               + material.ks * pow(max(dot(e, r), 0.0), material.shininess);
    let i = material.ka * light.ambient + light.color * direct * inv_d;
    return clamp(i * material.color, vec3(0.0), vec3(1.0));
}
