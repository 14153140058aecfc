// expect: fail distance
// Used dot(toLight, toLight) as "the distance", which is d², giving 1/d² falloff.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - vertex.position;
    let dist = dot(toLight, toLight);
    let n = normalize(vertex.normal);
    let l = normalize(toLight);
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let lit = material.kd * max(dot(n, l), 0.0) + material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (material.ka * light.ambient + light.color * lit / dist) * material.color;
}
