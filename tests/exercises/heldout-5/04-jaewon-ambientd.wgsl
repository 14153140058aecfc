// expect: fail the 1/d factor also divides the ambient term
// mistake on line 15: should be return (ambient + (diffuse + specular) / d) * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color;
    return (ambient + diffuse + specular) / d * material.color;
}
