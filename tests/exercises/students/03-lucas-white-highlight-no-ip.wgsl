// expect: fail ip
// Lucas thinks a highlight is always white and adds Ks*(V.R)^n as a grey value without Ip.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);

    let highlight = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let lit = material.ka * light.ambient + material.kd * max(dot(N, L), 0.0) * light.color;
    return (lit + vec3(highlight)) * material.color;
}
