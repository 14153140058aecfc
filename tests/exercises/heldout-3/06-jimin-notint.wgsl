// expect: fail C is the texel alone, objectColor (material.color) dropped
// mistake on line 6: should be let C = texel(fragment.uv) * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let C = texel(fragment.uv);
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let d = distance(fragment.position, light.position);
    let kd = material.kd * max(dot(N, L), 0.0);
    let ks = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (material.ka * light.ambient + light.color * (kd + ks) / d) * C;
}
