// expect: fail diffuse
// Used Valve's half-Lambert (N.L*0.5+0.5) because it "looks softer" instead of max(N.L, 0).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let wrap = dot(N, L) * 0.5 + 0.5;
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * wrap * light.color;
    return (ambient + diffuse) * material.color;
}
