// expect: fail the intensity is clamped to 0…1 before it is multiplied by the colour, so bright parts of a coloured object come out too dark
// mistake on line 15: should be return I * material.color;
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let toLight = light.position - vertex.position;
    let d = length(toLight);
    let l = toLight / d;
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    let I = material.ka * light.ambient + light.color * (diffuse + specular) / d;
    return clamp(I, vec3<f32>(0.0), vec3<f32>(1.0)) * material.color;
}
