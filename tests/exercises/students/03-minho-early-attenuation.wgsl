// expect: fail distance
// Minho already divides Ip by d, which exercise 3 (like the listing) leaves out.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let d = distance(light.position, fragment.position);
    let ip = light.color / d;

    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0) * ip;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * ip;
    return (ambient + diffuse + specular) * material.color;
}
