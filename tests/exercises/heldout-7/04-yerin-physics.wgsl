// expect: fail the light falls off as 1/d² instead of the lecture's 1/d
// mistake on line 13: should be let attenuation = 1.0 / dist;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let dist = length(toLight);
    let L = toLight / dist;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    // 물리적으로 빛은 거리 제곱에 반비례한다
    let attenuation = 1.0 / (dist * dist);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color * attenuation;
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess) * light.color * attenuation;
    return (ambient + diffuse + specular) * material.color;
}
