// expect: fail distance
// Moved exercise 3 (not 4) into the vertex stage, so there is no 1/d.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(vertex.normal);
    let L = normalize(light.position - vertex.position);
    let V = normalize(vertex.view_position - vertex.position);
    let R = reflect(-L, N);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess) * light.color;
    return (ambient + diffuse + specular) * material.color;
}
