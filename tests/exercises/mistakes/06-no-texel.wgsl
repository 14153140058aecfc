// expect: fail texture
// A usual mistake.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let lit = light.color / d;
    let intensity = material.ka * light.ambient
        + lit * material.kd * max(dot(n, l), 0.0)
        + lit * material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    let c = material.color;
    return intensity * c;
}
