// expect: fail ambient
// Multiplied the whole intensity, ambient included, by the cone factor (dark outside the cone).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let d = length(light.position - fragment.position);
    let spot = clamp((dot(-l, light.direction) - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color / d;
    return spot * (ambient + diffuse + specular) * material.color;
}
