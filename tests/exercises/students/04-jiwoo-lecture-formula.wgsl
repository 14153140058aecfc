// expect: pass
// Jiwoo writes the lecture's formula literally: I = Ka*Ia + (Ip/d)*(Kd*max(N.L,0) + Ks*max(V.R,0)^n), pixel = I*C.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = normalize(toLight);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);

    let I = material.ka * light.ambient
          + (light.color / d) * (material.kd * max(dot(N, L), 0.0)
                                 + material.ks * pow(max(dot(V, R), 0.0), material.shininess));
    return I * material.color;
}
