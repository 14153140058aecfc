// expect: fail normal
// Kim normalizes L and V but uses the interpolated normal without normalizing it.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = fragment.normal;
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = normalize(to_light);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);

    let i = material.ka * light.ambient
          + light.color / d * (material.kd * max(dot(n, l), 0.0)
                               + material.ks * pow(max(dot(v, r), 0.0), material.shininess));
    return i * material.color;
}
