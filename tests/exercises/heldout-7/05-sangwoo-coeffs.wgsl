// expect: fail the diffuse term is weighted by Ks instead of Kd
// mistake on line 12: should be let Id = material.kd * max(dot(N, L), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(vertex.normal);
    let lightVec = light.position - vertex.position;
    let dist = length(lightVec);
    let L = lightVec / dist;
    let V = normalize(vertex.view_position - vertex.position);
    let R = reflect(-L, N);
    let Id = material.ks * max(dot(N, L), 0.0);
    let Is = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = material.ka * light.ambient + (light.color / dist) * (Id + Is);
    return I * material.color;
}
