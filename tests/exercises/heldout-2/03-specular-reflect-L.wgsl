// expect: fail reflect
// Passed L itself to reflect (GLSL-style confusion about the incident vector): reflect(L, N).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(l, n);
    let diff = material.kd * max(dot(n, l), 0.0);
    let spec = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (material.ka * light.ambient + (diff + spec) * light.color) * material.color;
}
