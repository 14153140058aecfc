// expect: fail the cone edge uses smoothstep (a cubic curve) instead of the linear ramp clamp((cos θ − cos outer)/(cos inner − cos outer), 0, 1)
// mistake on line 13: should be let spot = clamp((cosTheta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let lightVec = light.position - fragment.position;
    let d = length(lightVec);
    let L = normalize(lightVec);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let cosTheta = dot(-L, light.direction);
    let spot = smoothstep(light.cos_outer, light.cos_inner, cosTheta);
    let ambient = material.ka * light.ambient;
    let lit = light.color * spot / d;
    let diffuse = lit * material.kd * max(dot(N, L), 0.0);
    let specular = lit * material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (ambient + diffuse + specular) * material.color;
}
