// expect: fail the specular dot product is N·R instead of V·R
// mistake on line 13: should be let rv = max(dot(v, r), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    // 주변 + 산란 + 거울
    let a = material.ka * light.ambient;
    let dif = material.kd * max(dot(n, l), 0.0) * light.color;
    let rv = max(dot(n, r), 0.0);
    let spe = material.ks * pow(rv, material.shininess) * light.color;
    return (a + dif + spe) * material.color;
}
