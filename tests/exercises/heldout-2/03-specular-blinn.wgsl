// expect: fail blinn
// Used the Blinn-Phong half vector from a tutorial: max(N·H, 0)^n instead of V·R.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let h = normalize(l + v);
    let spec = pow(max(dot(n, h), 0.0), material.shininess);
    let diff = max(dot(n, l), 0.0);
    return (material.ka * light.ambient + (material.kd * diff + material.ks * spec) * light.color) * material.color;
}
