// expect: fail cone
// Hard-edged spot: select(0, 1, cosθ > cos_outer), the inner angle and linear step ignored.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let d = length(light.position - fragment.position);
    let inCone = select(0.0, 1.0, dot(-L, light.direction) > light.cos_outer);
    let direct = (light.color / d) * (material.kd * max(dot(N, L), 0.0) + material.ks * pow(max(dot(V, R), 0.0), material.shininess));
    return (material.ka * light.ambient + inCone * direct) * material.color;
}
