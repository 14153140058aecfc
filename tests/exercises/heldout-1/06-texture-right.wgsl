// expect: pass
// Exercise 4 with C = texel(uv) * material.color applied to the whole I.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let N = normalize(fragment.normal);
    let L = normalize(toLight);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = ambient + light.color / d * (diffuse + specular);
    let C = texel(fragment.uv) * material.color;
    return I * C;
}
