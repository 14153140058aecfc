// expect: fail the diffuse term takes N·V (the direction to the camera) instead of N·L
// mistake on line 12: should be let diffuse = max(dot(N, L), 0.0) * material.kd;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(vertex.normal);
    let V = normalize(vertex.view_position - vertex.position);
    let lightVector = light.position - vertex.position;
    let d = length(lightVector);
    let L = normalize(lightVector);
    let R = reflect(-L, N);
    let diffuse = max(dot(N, V), 0.0) * material.kd;
    let specular = pow(max(dot(V, R), 0.0), material.shininess) * material.ks;
    let ambient = light.ambient * material.ka;
    return (ambient + (diffuse + specular) * (light.color / d)) * material.color;
}
