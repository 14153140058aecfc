// expect: fail ambient
// Ambient written as Ka·Ip (light.color) as in the first listing's "ambientLight * lightColor".
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let C = texel(fragment.uv) * material.color;
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let d = length(light.position - fragment.position);
    let ambient = material.ka * light.color;
    let direct = (light.color / d) * (material.kd * max(dot(n, l), 0.0) + material.ks * pow(max(dot(v, r), 0.0), material.shininess));
    return (ambient + direct) * C;
}
