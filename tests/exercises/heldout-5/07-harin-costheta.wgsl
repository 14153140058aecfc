// expect: fail cos θ is taken with L (point to light) instead of −L (light to point), so the cone points the wrong way
// mistake on line 11: should be let cosTheta = dot(-L, light.direction);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = toLight / d;
    // 조명 방향과 광원->점 방향 사이의 각
    let cosTheta = dot(L, light.direction);
    let spot = clamp((cosTheta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let direct = material.kd * max(dot(N, L), 0.0) + material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = material.ka * light.ambient + light.color / d * spot * direct;
    return I * material.color;
}
