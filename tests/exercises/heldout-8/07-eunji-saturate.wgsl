// expect: pass
// the cone in its own helper with saturate(), −L taken as normalize(P − light) and dotted as dot(D, ·), cone and 1/d applied once to the direct sum
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 스포트라이트 원뿔 계수: 안쪽 원뿔 안 1, 바깥 원뿔 밖 0
fn spot_factor(light: Light, P: vec3<f32>) -> f32 {
    let fromLight = normalize(P - light.position);
    let cosTheta = dot(light.direction, fromLight);
    return saturate((cosTheta - light.cos_outer) / (light.cos_inner - light.cos_outer));
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = toLight / d;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let spot = spot_factor(light, fragment.position);
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = material.ka * light.ambient + light.color * ((diffuse + specular) * spot / d);
    return I * material.color;
}
