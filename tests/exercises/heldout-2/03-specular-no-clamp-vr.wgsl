// expect: fail max
// Forgot max(·,0) on V·R before pow: negative bases (NaN) are not cut off.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let spec = pow(dot(v, r), material.shininess);
    let diff = max(dot(n, l), 0.0);
    return (material.ka * light.ambient + material.kd * diff * light.color + material.ks * spec * light.color) * material.color;
}
