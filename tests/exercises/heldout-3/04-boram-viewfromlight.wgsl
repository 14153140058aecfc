// expect: fail V computed toward the light instead of the camera
// mistake on line 10: should be let V = normalize(fragment.view_position - fragment.position);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = normalize(toLight);
    let V = normalize(light.position - fragment.position);
    let R = reflect(-L, N);
    let diff = max(dot(N, L), 0.0);
    let spec = pow(max(dot(V, R), 0.0), material.shininess);
    let I = material.ka * light.ambient + (light.color / d) * (material.kd * diff + material.ks * spec);
    return I * material.color;
}
