// expect: fail view
// Subtracted the wrong way round: V = normalize(FragPos - viewPos), pointing away from the camera.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let C = texel(fragment.uv) * material.color;
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.position - fragment.view_position);
    let r = reflect(-l, n);
    let d = length(light.position - fragment.position);
    let I = material.ka * light.ambient + (light.color / d) * (material.kd * max(dot(n, l), 0.0) + material.ks * pow(max(dot(v, r), 0.0), material.shininess));
    return I * C;
}
