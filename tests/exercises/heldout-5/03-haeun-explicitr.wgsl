// expect: pass
// the reflection written out as 2(N·L)N − L, Korean comments, one sum of the three terms times Ip
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 단위 벡터들
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let ndl = dot(n, l);
    // 반사 벡터 R = 2(N·L)N - L  (reflect(-L, N)과 같다)
    let r = 2.0 * ndl * n - l;
    let spec = pow(max(dot(v, r), 0.0), material.shininess);
    // I = Ka·Ia + Ip·(Kd·max(N·L,0) + Ks·max(V·R,0)^n)   (1/d 없음)
    let intensity = material.ka * light.ambient + light.color * (material.kd * max(ndl, 0.0) + material.ks * spec);
    return intensity * material.color;
}
