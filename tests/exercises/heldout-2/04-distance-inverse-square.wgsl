// expect: fail distance
// "Physically correct" inverse-square falloff: Ip / (d*d) instead of Ip / d.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toL = light.position - fragment.position;
    let d2 = dot(toL, toL);
    let n = normalize(fragment.normal);
    let l = normalize(toL);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let lit = material.kd * max(dot(n, l), 0.0) + material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (material.ka * light.ambient + light.color * lit / d2) * material.color;
}
