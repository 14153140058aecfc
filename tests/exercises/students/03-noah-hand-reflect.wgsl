// expect: pass
// Noah writes the reflection by hand as R = 2(N.L)N - L and factors Ip out of diffuse + specular.
#import phong_lab::exercise::{Fragment, Light, Material}

fn mirror(n: vec3<f32>, l: vec3<f32>) -> vec3<f32> {
    return 2.0 * dot(n, l) * n - l;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = mirror(n, l);

    let kd_term = material.kd * max(dot(n, l), 0.0);
    let ks_term = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    let i = material.ka * light.ambient + light.color * (kd_term + ks_term);
    return clamp(i * material.color, vec3(0.0), vec3(1.0));
}
