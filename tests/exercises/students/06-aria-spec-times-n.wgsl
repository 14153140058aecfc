// expect: fail shininess
// Aria multiplies max(V.R, 0) by the shininess instead of raising it to the power n.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let d = length(light.position - fragment.position);

    let spec = max(dot(V, R), 0.0) * material.shininess;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color / d;
    let specular = material.ks * spec * light.color / d;
    let ambient = material.ka * light.ambient;

    let objectColor = texel(fragment.uv) * material.color;
    return (ambient + diffuse + specular) * objectColor;
}
