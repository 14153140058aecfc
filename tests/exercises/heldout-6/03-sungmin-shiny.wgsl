// expect: fail the shininess is hard-coded as 128 (the listing's value) instead of the material's n
// mistake on line 15: should be let spec = pow(max(dot(v, r), 0.0), material.shininess);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    // 주변 조명 + 산란 반사
    let amb = material.ka * light.ambient;
    let diff = max(dot(n, l), 0.0);
    let dif = material.kd * diff * light.color;
    // 광택 계수 128 (강의 자료의 값)
    let spec = pow(max(dot(v, r), 0.0), 128.0);
    let spe = material.ks * spec * light.color;
    return (amb + dif + spe) * material.color;
}
