// expect: pass
// Exercise 4's formula evaluated per vertex, parameters named as in the starter.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let to_light = light.position - vertex.position;
    let d = length(to_light);
    let l = normalize(to_light);
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (ambient + light.color / d * (diffuse + specular)) * material.color;
}
