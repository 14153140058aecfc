// expect: fail intensity I clamped to 0..1 before being multiplied by C
// mistake on line 14: should be let I = ambient + light.color / d * (diffuse + specular);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(vertex.normal);
    let L = normalize(light.position - vertex.position);
    let V = normalize(vertex.view_position - vertex.position);
    let R = reflect(-L, N);
    let d = length(light.position - vertex.position);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = clamp(ambient + light.color / d * (diffuse + specular), vec3(0.0), vec3(1.0));
    return I * material.color;
}
