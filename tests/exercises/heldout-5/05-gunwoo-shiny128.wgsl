// expect: fail the shininess is the listing's constant 128 instead of material.shininess
// mistake on line 13: should be let spec = pow(max(dot(v, r), 0.0), material.shininess);
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let to_light = light.position - vertex.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    // 광택 계수 128 (강의 슬라이드)
    let spec = pow(max(dot(v, r), 0.0), 128.0);
    let diff = max(dot(n, l), 0.0);
    let I = material.ka * light.ambient + light.color / d * (material.kd * diff + material.ks * spec);
    return I * material.color;
}
