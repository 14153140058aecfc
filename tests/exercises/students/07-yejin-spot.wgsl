// expect: pass
// Yejin computes cos(theta) = dot(-L, D), the clamped linear cone factor, and applies it to diffuse and specular only.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = toLight / d;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);

    // 스포트라이트 원뿔
    let cosTheta = dot(-L, light.direction);
    let factor = clamp((cosTheta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess) * light.color / d;
    return (ambient + factor * (diffuse + specular)) * material.color;
}
