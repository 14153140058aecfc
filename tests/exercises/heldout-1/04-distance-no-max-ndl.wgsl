// expect: fail max
// Clamped V.R but not N.L, so the unlit side subtracts from the ambient term.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let N = normalize(fragment.normal);
    let L = normalize(toLight);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let diffuse = material.kd * dot(N, L);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (material.ka * light.ambient + light.color / d * (diffuse + specular)) * material.color;
}
