// expect: fail specular
// Jumped ahead and added a Phong highlight to the ambient-only exercise.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let spec = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color;
    return (material.ka * light.ambient + spec) * material.color;
}
