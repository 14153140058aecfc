// expect: fail smoothstep makes the edge an S-curve in cos θ instead of the linear ramp
// mistake on line 14: should be let spot = clamp((cos_theta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let cos_theta = dot(-l, light.direction);
    // 안쪽 원뿔과 바깥 원뿔 사이를 부드럽게
    let spot = smoothstep(light.cos_outer, light.cos_inner, cos_theta);
    let lit = light.color * spot / d;
    let diffuse = material.kd * max(dot(n, l), 0.0) * lit;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * lit;
    return material.ka * light.ambient * material.color + (diffuse + specular) * material.color;
}
