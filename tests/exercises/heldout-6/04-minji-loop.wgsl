// expect: pass
// diffuse and specular summed in a for loop over coefficient/value arrays, Ip/d applied once at the end
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let p2l = light.position - fragment.position;
    let dist = length(p2l);
    let l = normalize(p2l);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);

    // 계수와 각 항의 값 (산란반사, 거울반사)
    var k = array<f32, 2>(material.kd, material.ks);
    var t = array<f32, 2>(max(dot(n, l), 0.0), pow(max(dot(v, r), 0.0), material.shininess));
    var direct = 0.0;
    for (var i = 0; i < 2; i++) {
        direct += k[i] * t[i];
    }
    // Ip/d 는 두 항의 합에 한 번만 곱한다
    let I = material.ka * light.ambient + light.color * direct / dist;
    return I * material.color;
}
