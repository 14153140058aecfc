// expect: fail specular term scaled by Kd instead of Ks
// mistake on line 14: should be let specular = material.ks * spec;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(vertex.normal);
    let L = normalize(light.position - vertex.position);
    let V = normalize(vertex.view_position - vertex.position);
    let R = reflect(-L, N);
    let d = distance(light.position, vertex.position);
    let diff = max(dot(N, L), 0.0);
    let spec = pow(max(dot(V, R), 0.0), material.shininess);
    let diffuse = material.kd * diff;
    let specular = material.kd * spec;
    let I = material.ka * light.ambient + (light.color / d) * (diffuse + specular);
    return I * material.color;
}
