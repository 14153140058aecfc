// expect: pass
// one helper function per term, Ip/d factored out of the bracket as in the lecture's formula, sqrt(dot) for d
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 산란반사: Kd * max(N.L, 0)
fn diffuse_part(n: vec3<f32>, l: vec3<f32>, kd: f32) -> f32 {
    return kd * max(dot(n, l), 0.0);
}

// 거울반사: Ks * max(V.R, 0)^n
fn specular_part(v: vec3<f32>, r: vec3<f32>, ks: f32, shininess: f32) -> f32 {
    return ks * pow(max(dot(v, r), 0.0), shininess);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let delta = light.position - fragment.position;
    let dist = sqrt(dot(delta, delta));       // 표면에서 광원까지의 거리 d
    let l = delta / dist;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    // I = Ka*Ia + Ip/d * (Kd*(N.L) + Ks*(V.R)^n)
    let bracket = diffuse_part(n, l, material.kd) + specular_part(v, r, material.ks, material.shininess);
    let i = material.ka * light.ambient + (light.color / dist) * bracket;
    return i * material.color;
}
