// expect: fail the intensity I is clamped to 0…1 before it is multiplied by the colour C (the clamp belongs to I ⊙ C, and the app does it)
// mistake on line 16: should be return intensity * material.color;
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let to_light = light.position - vertex.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    let intensity = material.ka * light.ambient + light.color / d * (diffuse + specular);
    // 조명 세기는 0~1 범위로 자른다
    return clamp(intensity, vec3<f32>(0.0), vec3<f32>(1.0)) * material.color;
}
