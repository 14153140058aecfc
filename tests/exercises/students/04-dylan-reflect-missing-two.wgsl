// expect: fail reflect
// Dylan writes the reflection by hand but drops the factor 2: R = (N.L)N - L.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn reflect_light(N: vec3<f32>, L: vec3<f32>) -> vec3<f32> {
    return dot(N, L) * N - L;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = toLight / d;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect_light(N, L);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess) * light.color / d;
    return (ambient + diffuse + specular) * material.color;
}
