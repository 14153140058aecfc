// expect: fail V points from the camera to the surface instead of from the surface to the camera
// mistake on line 8: should be let V = normalize(fragment.view_position - fragment.position);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.position - fragment.view_position);
    let R = reflect(-L, N);
    let amb = material.ka * light.ambient;
    let dif = material.kd * max(dot(N, L), 0.0);
    let spe = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (amb + (dif + spe) * light.color) * material.color;
}
