// expect: fail the interpolated normal is used without normalizing it
// mistake on line 11: should be let n = normalize(fragment.normal);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 램버트 코사인 법칙
fn lambert(n: vec3<f32>, l: vec3<f32>) -> f32 {
    return max(dot(n, l), 0.0);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = fragment.normal;
    let l = normalize(light.position - fragment.position);
    let amb = material.ka * light.ambient;
    let dif = material.kd * lambert(n, l) * light.color;
    return (amb + dif) * material.color;
}
