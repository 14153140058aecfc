// expect: fail distance
// Measured d from the camera to the light instead of from the surface point to the light.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let d = distance(light.position, fragment.view_position);
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let ambient = material.ka * light.ambient;
    let lit = material.kd * max(dot(N, L), 0.0) + material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (ambient + light.color / d * lit) * material.color;
}
