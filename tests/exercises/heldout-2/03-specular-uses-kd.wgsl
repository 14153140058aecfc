// expect: fail specular
// Copy-pasted the diffuse line and left material.kd on the specular term instead of ks.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color;
    let specular = material.kd * pow(max(dot(v, r), 0.0), material.shininess) * light.color;
    return (material.ka * light.ambient + diffuse + specular) * material.color;
}
