// expect: fail d is measured to the camera (view_position) instead of to the light
// mistake on line 8: should be let d = length(light.position - vertex.position);
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    // 거리 d: 표면에서 광원까지
    let d = length(vertex.view_position - vertex.position);
    let l = normalize(light.position - vertex.position);
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let lit = light.color / d;
    let diffuse = lit * material.kd * max(dot(n, l), 0.0);
    let specular = lit * material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (material.ka * light.ambient + diffuse + specular) * material.color;
}
