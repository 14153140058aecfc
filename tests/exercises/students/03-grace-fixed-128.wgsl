// expect: fail shininess
// Grace copies the listing's shininess of 128 as a constant instead of using material.shininess.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

const SHININESS: f32 = 128.0;

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);

    let spec = pow(max(dot(V, R), 0.0), SHININESS);
    let I = material.ka * light.ambient
          + material.kd * max(dot(N, L), 0.0) * light.color
          + material.ks * spec * light.color;
    return I * material.color;
}
