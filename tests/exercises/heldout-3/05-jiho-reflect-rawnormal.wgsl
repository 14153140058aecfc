// expect: fail R reflected about the unnormalized normal
// mistake on line 11: should be let R = reflect(-L, N);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(vertex.normal);
    let toLight = light.position - vertex.position;
    let d = length(toLight);
    let L = toLight / d;
    let V = normalize(vertex.view_position - vertex.position);
    let R = reflect(-L, vertex.normal);
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = material.ka * light.ambient + light.color / d * (diffuse + specular);
    return I * material.color;
}
