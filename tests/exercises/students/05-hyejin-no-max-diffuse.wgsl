// expect: fail max
// Hyejin clamps V.R but not N.L, so vertices facing away from the light get a negative diffuse term.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(vertex.normal);
    let toL = light.position - vertex.position;
    let d = length(toL);
    let L = normalize(toL);
    let V = normalize(vertex.view_position - vertex.position);
    let R = reflect(-L, N);

    let diff = material.kd * dot(N, L);
    let spec = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = material.ka * light.ambient + (light.color / d) * (diff + spec);
    return I * material.color;
}
