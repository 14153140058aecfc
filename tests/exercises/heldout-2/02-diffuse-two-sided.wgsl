// expect: fail max
// Two-sided lighting: abs(N·L) instead of max(N·L, 0), so back faces light up too.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let lambert = abs(dot(n, l));
    return (material.ka * light.ambient + material.kd * lambert * light.color) * material.color;
}
