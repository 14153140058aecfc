// expect: fail Blinn-Phong N·H with the half vector instead of the lecture's V·R
// mistake on line 12: should be let spec = pow(max(dot(v, reflect(-l, n)), 0.0), material.shininess);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let ambient = material.ka * light.ambient;
    let diff = max(dot(n, l), 0.0);
    // 하이라이트: 하프 벡터 H = normalize(L + V) (계산이 더 간단함)
    let spec = pow(max(dot(n, normalize(l + v)), 0.0), material.shininess);
    let lit = ambient + (material.kd * diff + material.ks * spec) * light.color;
    return lit * material.color;
}
