// expect: fail V is the camera's position normalized, not the direction from the vertex to the camera
// mistake on line 9: should be let V = normalize(vertex.view_position - vertex.position);
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(vertex.normal);
    let L = normalize(light.position - vertex.position);
    let d = distance(light.position, vertex.position);
    let V = normalize(vertex.view_position);
    let R = reflect(-L, N);
    let kd_term = material.kd * max(dot(N, L), 0.0);
    let ks_term = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (material.ka * light.ambient + light.color * (kd_term + ks_term) / d) * material.color;
}
