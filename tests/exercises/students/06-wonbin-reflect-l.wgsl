// expect: fail reflect
// Wonbin's texturing is right, but he calls reflect(L, N) instead of reflect(-L, N).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let C = texel(fragment.uv) * material.color;
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = toLight / d;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(L, N);

    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (material.ka * light.ambient + light.color / d * (diffuse + specular)) * C;
}
