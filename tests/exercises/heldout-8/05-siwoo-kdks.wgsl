// expect: fail the specular term is weighted by the diffuse coefficient Kd instead of Ks
// mistake on line 13: should be let s = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let to_light = light.position - vertex.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let df = material.kd * max(dot(n, l), 0.0);
    let s = material.kd * pow(max(dot(v, r), 0.0), material.shininess);
    // 주변 + (Ip/d)(산란 + 거울반사)
    return (material.ka * light.ambient + (df + s) * light.color / d) * material.color;
}
