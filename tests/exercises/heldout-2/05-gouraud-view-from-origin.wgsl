// expect: fail view
// View vector taken as the camera position itself, V = normalize(viewPos), not viewPos - vertex.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let l = normalize(light.position - vertex.position);
    let v = normalize(vertex.view_position);
    let r = reflect(-l, n);
    let d = length(light.position - vertex.position);
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color / d;
    return (material.ka * light.ambient + diffuse + specular) * material.color;
}
