// expect: fail d is computed as dot(toLight, toLight), which is d², so the light falls off as 1/d²
// mistake on line 8: should be let d = length(toLight);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    // 표면에서 광원까지의 거리 d
    let d = dot(toLight, toLight);
    let L = normalize(toLight);
    let N = normalize(fragment.normal);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = ambient + (light.color / d) * (diffuse + specular);
    return I * material.color;
}
