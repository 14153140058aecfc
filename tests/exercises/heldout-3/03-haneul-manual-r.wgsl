// expect: pass
// Exercise 3: R written out as 2(N·L)N - L, normalizing with inverseSqrt.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn unit(v: vec3<f32>) -> vec3<f32> {
    return v * inverseSqrt(dot(v, v));
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = unit(fragment.normal);
    let L = unit(light.position - fragment.position);
    let V = unit(fragment.view_position - fragment.position);
    let NdotL = dot(N, L);
    // R = 2(N.L)N - L, which is reflect(-L, N)
    let R = 2.0 * NdotL * N - L;
    let spec = pow(max(dot(V, R), 0.0), material.shininess);
    let I = material.ka * light.ambient
        + light.color * (material.kd * max(NdotL, 0.0) + material.ks * spec);
    return I * material.color;
}
