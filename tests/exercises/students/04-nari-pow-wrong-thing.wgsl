// expect: fail shininess
// Nari puts Ks inside the power, computing (Ks*max(V.R,0))^n instead of Ks*max(V.R,0)^n.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let d = length(light.position - fragment.position);

    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = pow(material.ks * max(dot(v, r), 0.0), material.shininess);
    let i = material.ka * light.ambient + light.color * (diffuse + specular) / d;
    return i * material.color;
}
