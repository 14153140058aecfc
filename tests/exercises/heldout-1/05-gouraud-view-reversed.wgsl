// expect: fail view
// V taken from the camera toward the vertex (position - view_position).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - vertex.position;
    let d = length(toLight);
    let N = normalize(vertex.normal);
    let L = normalize(toLight);
    let V = normalize(vertex.position - vertex.view_position);
    let R = reflect(-L, N);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (ambient + light.color / d * (diffuse + specular)) * material.color;
}
