// expect: fail R = reflect(L, N) instead of reflect(-L, N)
// mistake on line 9: should be let R = reflect(-L, N);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(L, N);
    let diff = max(dot(N, L), 0.0);
    let spec = pow(max(dot(V, R), 0.0), material.shininess);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * diff * light.color;
    let specular = material.ks * spec * light.color;
    return (ambient + diffuse + specular) * material.color;
}
