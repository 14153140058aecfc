// expect: fail V points from the camera to the vertex instead of from the vertex to the camera
// mistake on line 9: should be let v = normalize(vertex.view_position - vertex.position);
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let d = distance(light.position, vertex.position);
    let l = normalize(light.position - vertex.position);
    let v = normalize(vertex.position - vertex.view_position);
    let r = reflect(-l, n);
    let ip = light.color / d;
    let diffuse = ip * material.kd * max(dot(n, l), 0.0);
    let specular = ip * material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (material.ka * light.ambient + diffuse + specular) * material.color;
}
