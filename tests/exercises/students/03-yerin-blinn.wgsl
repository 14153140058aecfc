// expect: fail blinn
// Yerin found Blinn-Phong online and uses the half vector N.H instead of the lecture's V.R.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    // 하프 벡터가 더 빠르다고 해서
    let h = normalize(l + v);

    let amb = material.ka * light.ambient;
    let dif = material.kd * max(dot(n, l), 0.0) * light.color;
    let spe = material.ks * pow(max(dot(n, h), 0.0), material.shininess) * light.color;
    return (amb + dif + spe) * material.color;
}
