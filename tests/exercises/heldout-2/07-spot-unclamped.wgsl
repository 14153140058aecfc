// expect: fail cone
// Forgot to clamp the spot factor: it exceeds 1 inside the cone and goes negative outside.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let d = length(light.position - fragment.position);
    let theta = dot(-l, light.direction);
    let intensity = (theta - light.cos_outer) / (light.cos_inner - light.cos_outer);
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color / d * intensity;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color / d * intensity;
    return (material.ka * light.ambient + diffuse + specular) * material.color;
}
