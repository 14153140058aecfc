// expect: pass
// Cone factor in a helper with saturate(); multiplies it into Ip/d before the two terms.
#import phong_lab::exercise::{Fragment, Light, Material}

// 스포트라이트 원뿔 계수: 안쪽 1, 바깥쪽 0, 사이는 선형
fn cone_factor(l: vec3<f32>, lt: Light) -> f32 {
    let cos_theta = dot(-l, lt.direction);
    let epsilon = lt.cos_inner - lt.cos_outer;
    return saturate((cos_theta - lt.cos_outer) / epsilon);
}

fn shade(f: Fragment, lt: Light, m: Material) -> vec3<f32> {
    let to_light = lt.position - f.position;
    let l = normalize(to_light);
    let n = normalize(f.normal);
    let v = normalize(f.view_position - f.position);
    let r = reflect(-l, n);
    let ip = lt.color * cone_factor(l, lt) / length(to_light);
    let diff = m.kd * max(dot(n, l), 0.0) * ip;
    let spec = m.ks * pow(max(dot(v, r), 0.0), m.shininess) * ip;
    return (m.ka * lt.ambient + diff + spec) * m.color;
}
