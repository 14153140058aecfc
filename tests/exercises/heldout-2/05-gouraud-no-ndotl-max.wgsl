// expect: fail max
// Forgot max(·,0) on N·L, so vertices facing away subtract light (clamped later by the app).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let l = normalize(light.position - vertex.position);
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let d = length(light.position - vertex.position);
    let diffuse = material.kd * dot(n, l);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (material.ka * light.ambient + light.color / d * (diffuse + specular)) * material.color;
}
