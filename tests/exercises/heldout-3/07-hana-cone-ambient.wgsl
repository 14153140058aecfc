// expect: fail cone factor also multiplies the ambient term
// mistake on line 16: should be let I = ambient + spot * (light.color / d) * (diffuse + specular);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let d = length(light.position - fragment.position);
    let theta = dot(-L, light.direction);
    let spot = clamp((theta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = spot * (ambient + (light.color / d) * (diffuse + specular));
    return I * material.color;
}
