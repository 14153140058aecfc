// expect: pass
// Ben normalizes with inverseSqrt and uses select() as his max(x, 0).
#import phong_lab::exercise::{Fragment, Light, Material}

fn unit(v: vec3<f32>) -> vec3<f32> {
    return v * inverseSqrt(dot(v, v));
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = unit(fragment.normal);
    let l = unit(light.position - fragment.position);
    let cosine = dot(n, l);
    let lambert = select(0.0, cosine, cosine > 0.0);
    let i = material.ka * light.ambient + material.kd * lambert * light.color;
    return i * material.color;
}
