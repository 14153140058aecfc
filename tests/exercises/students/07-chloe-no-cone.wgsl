// expect: fail cone
// Chloe submits exercise 4 as is: the spot lights everything, with no cone factor.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let lv = light.position - fragment.position;
    let d = length(lv);
    let l = normalize(lv);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color / d;
    return (ambient + diffuse + specular) * material.color;
}
