// expect: fail diffuse uses abs(N·L) (two-sided) instead of max(N·L, 0)
// mistake on line 12: should be let diff = max(dot(N, L), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let C = texel(fragment.uv) * material.color;
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let d = length(light.position - fragment.position);
    let diff = abs(dot(N, L));
    let spec = pow(max(dot(V, R), 0.0), material.shininess);
    let I = material.ka * light.ambient + (light.color / d) * (material.kd * diff + material.ks * spec);
    return I * C;
}
