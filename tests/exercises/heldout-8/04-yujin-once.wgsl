// expect: pass
// distance() for d, the direct light accumulated in a var and divided by d once, Korean comments
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 실습 4: 거리 d 로 나누기 (Ip / d)
fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let d = distance(light.position, fragment.position);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    // 산란 + 거울반사 (감쇠 전)
    var direct = material.kd * max(dot(N, L), 0.0) * light.color;
    direct += material.ks * pow(max(dot(V, R), 0.0), material.shininess) * light.color;
    // 주변 조명은 거리와 무관
    let I = material.ka * light.ambient + direct / d;
    return I * material.color;
}
