// expect: fail Blinn-Phong half vector max(N·H,0)^n used instead of max(V·R,0)^n
// mistake on line 10: should be let spec = pow(max(dot(V, reflect(-L, N)), 0.0), material.shininess);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let diff = max(dot(N, L), 0.0);
    let spec = pow(max(dot(N, normalize(L + V)), 0.0), material.shininess);
    let I = material.ka * light.ambient + light.color * (material.kd * diff + material.ks * spec);
    return I * material.color;
}
