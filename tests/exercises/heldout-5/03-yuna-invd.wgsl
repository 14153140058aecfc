// expect: fail diffuse and specular are divided by d although exercise 3 follows the listing (no 1/d)
// mistake on line 13: should be let lit = light.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toL = light.position - fragment.position;
    let dist = length(toL);
    let L = toL / dist;
    let N = normalize(fragment.normal);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    // 강의 공식: Ip / d
    let lit = light.color / dist;
    let diffuse = lit * material.kd * max(dot(N, L), 0.0);
    let specular = lit * material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (material.ka * light.ambient + diffuse + specular) * material.color;
}
