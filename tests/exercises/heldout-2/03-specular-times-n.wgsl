// expect: fail shininess
// Multiplied by the shininess instead of raising to it: max(V·R,0) * n.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let s = max(dot(v, r), 0.0) * material.shininess;
    return (material.ka * light.ambient + material.kd * max(dot(n, l), 0.0) * light.color + material.ks * s * light.color) * material.color;
}
