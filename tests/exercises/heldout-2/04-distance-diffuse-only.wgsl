// expect: fail distance
// Attenuated the diffuse term but forgot the 1/d on the specular term.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let to_light = light.position - fragment.position;
    let dist = length(to_light);
    let n = normalize(fragment.normal);
    let l = normalize(to_light);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color / dist;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color;
    return (material.ka * light.ambient + diffuse + specular) * material.color;
}
