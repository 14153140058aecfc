// expect: fail diffuse
// Jisoo keeps Ka on the ambient term but forgets to scale the diffuse term by Kd.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    // 난반사
    let diff = max(dot(n, l), 0.0) * light.color;
    let amb = material.ka * light.ambient;
    return (amb + diff) * material.color;
}
