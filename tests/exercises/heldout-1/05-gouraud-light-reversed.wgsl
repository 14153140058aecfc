// expect: fail light
// L computed from the light to the vertex; the lit side ends up facing away from the lamp.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let d = distance(light.position, vertex.position);
    let N = normalize(vertex.normal);
    let L = normalize(vertex.position - light.position);
    let V = normalize(vertex.view_position - vertex.position);
    let R = reflect(-L, N);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (ambient + light.color / d * (diffuse + specular)) * material.color;
}
