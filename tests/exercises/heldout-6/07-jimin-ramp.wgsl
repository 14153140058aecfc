// expect: pass
// the cone ramp written as (cos θ − cos outer)·(1/(cos inner − cos outer)) with D·(−L), everything folded into one scale factor
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let invD = 1.0 / length(toLight);
    let L = toLight * invD;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    // 원뿔 안/밖 보간 (inner 에서 1, outer 에서 0)
    let cosTheta = dot(light.direction, -L);
    let ramp = (cosTheta - light.cos_outer) * (1.0 / (light.cos_inner - light.cos_outer));
    let scale = clamp(ramp, 0.0, 1.0) * invD;
    let direct = material.kd * max(dot(N, L), 0.0) + material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return material.color * (material.ka * light.ambient + light.color * (scale * direct));
}
