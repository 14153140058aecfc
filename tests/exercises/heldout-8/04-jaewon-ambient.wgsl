// expect: fail the whole sum is divided by d, so the ambient term is attenuated too
// mistake on line 14: should be let I = material.ka * light.ambient + (diffuse + specular) / d;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let toL = light.position - fragment.position;
    let d = length(toL);
    let l = toL / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color;
    let I = (material.ka * light.ambient + diffuse + specular) / d;
    return I * material.color;
}
