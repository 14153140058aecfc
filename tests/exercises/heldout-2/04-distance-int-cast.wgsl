// expect: fail distance
// Integer mix-up: attenuation as i32 division 1 / max(i32(d), 1) cast to f32, so it is 1 or 0, not 1/d.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let d = length(light.position - fragment.position);
    let att = f32(1 / max(i32(d), 1));
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color * att;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color * att;
    return (material.ka * light.ambient + diffuse + specular) * material.color;
}
