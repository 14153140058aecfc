// expect: fail texture
// Applied the texture only to the diffuse term (the "diffuse map" idea); ambient and specular use material.color alone.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let tex = texel(fragment.uv);
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let d = length(light.position - fragment.position);
    let ambient = material.ka * light.ambient * material.color;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color / d * material.color * tex;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color / d * material.color;
    return ambient + diffuse + specular;
}
