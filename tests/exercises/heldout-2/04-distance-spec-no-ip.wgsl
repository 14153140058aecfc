// expect: fail ip
// Specular term written as Ks·(V·R)^n / d without the light colour Ip.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let d = length(light.position - fragment.position);
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color / d;
    let specular = vec3(material.ks * pow(max(dot(v, r), 0.0), material.shininess) / d);
    return (material.ka * light.ambient + diffuse + specular) * material.color;
}
