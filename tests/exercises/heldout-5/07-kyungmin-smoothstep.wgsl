// expect: fail the cone uses smoothstep (a cubic in cos θ) instead of the linear clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1)
// mistake on line 14: should be let cone = clamp((cos_theta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let cos_theta = dot(-l, light.direction);
    // 원뿔 가장자리를 부드럽게
    let cone = smoothstep(light.cos_outer, light.cos_inner, cos_theta);
    let lit = light.color / d * cone;
    let diffuse = lit * material.kd * max(dot(n, l), 0.0);
    let specular = lit * material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (material.ka * light.ambient + diffuse + specular) * material.color;
}
