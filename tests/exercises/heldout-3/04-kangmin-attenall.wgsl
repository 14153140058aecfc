// expect: fail 1/d also applied to the ambient term
// mistake on line 14: should be let I = ambient + (diffuse + specular) / d;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let d = length(light.position - fragment.position);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess) * light.color;
    let I = (ambient + diffuse + specular) / d;
    return I * material.color;
}
