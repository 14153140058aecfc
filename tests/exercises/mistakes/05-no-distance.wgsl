// expect: fail distance
// A usual mistake.
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let to_light = light.position - vertex.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    let intensity = material.ka * light.ambient + light.color * (diffuse + specular);
    return intensity * material.color;
}
