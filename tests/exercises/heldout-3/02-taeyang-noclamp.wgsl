// expect: fail N·L not clamped at zero, so back-facing points go below ambient
// mistake on line 8: should be let lambert = max(dot(n, l), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let lambert = dot(n, l);
    let intensity = material.ka * light.ambient + material.kd * lambert * light.color;
    return intensity * material.color;
}
