// expect: fail distance
// Jaemin takes d = length(L) after L has been normalized, so d is always 1 and nothing is attenuated.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let l = normalize(light.position - vertex.position);
    let d = length(l);
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);

    let ip = light.color / d;
    let diffuse = material.kd * max(dot(n, l), 0.0) * ip;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * ip;
    return (material.ka * light.ambient + diffuse + specular) * material.color;
}
