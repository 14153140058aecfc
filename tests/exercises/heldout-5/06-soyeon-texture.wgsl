// expect: pass
// C built first as material.color * texel, Korean comments, the colour distributed over the ambient and direct parts
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 재질의 색 = 텍스처 색 ⊙ 재질 색
    let base = material.color * texel(fragment.uv);
    let n = normalize(fragment.normal);
    let lv = light.position - fragment.position;
    let d = length(lv);
    let l = lv / d;
    let e = normalize(fragment.view_position - fragment.position);
    let rr = reflect(-l, n);
    let kd_part = material.kd * max(dot(n, l), 0.0);
    let ks_part = material.ks * pow(max(dot(e, rr), 0.0), material.shininess);
    let direct = (light.color / d) * (kd_part + ks_part);
    return base * (light.ambient * material.ka) + base * direct;
}
