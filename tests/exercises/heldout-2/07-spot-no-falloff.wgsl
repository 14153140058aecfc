// expect: fail distance
// Copied exercise 3 (no 1/d) as the base and only added the cone factor.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let spot = clamp((dot(-l, light.direction) - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color;
    return (material.ka * light.ambient + spot * (diffuse + specular)) * material.color;
}
