// expect: fail ambient
// Divided the whole sum by d, so the ambient term fades with distance too.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let d = length(light.position - fragment.position);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color;
    return (ambient + diffuse + specular) / d * material.color;
}
