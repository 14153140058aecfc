// expect: fail ambient
// Ambient written as Ia alone, the Ka coefficient dropped.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let l = normalize(light.position - vertex.position);
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let d = length(light.position - vertex.position);
    let ambient = light.ambient;
    let direct = (light.color / d) * (material.kd * max(dot(n, l), 0.0) + material.ks * pow(max(dot(v, r), 0.0), material.shininess));
    return (ambient + direct) * material.color;
}
