// expect: fail Ks is put inside the power, (Ks·V·R)^n instead of Ks·(V·R)^n
// mistake on line 13: should be let ks_term = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let l_vec = light.position - vertex.position;
    let d = length(l_vec);
    let l = l_vec / d;
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let kd_term = material.kd * max(dot(n, l), 0.0);
    let ks_term = pow(material.ks * max(dot(v, r), 0.0), material.shininess);
    let light_part = light.color / d * (kd_term + ks_term);
    return (material.ka * light.ambient + light_part) * material.color;
}
