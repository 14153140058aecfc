// expect: pass
// 실습 3: 주변 + 산란반사 + 거울반사 (1/d 없음)
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 법선 벡터는 단위 벡터여야 한다
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    // 반사 벡터 R = 2(N·L)N - L  (reflect(-L, N)과 같다)
    let NdotL = dot(N, L);
    let R = 2.0 * NdotL * N - L;
    let diffuse = material.kd * max(NdotL, 0.0);
    let specular = material.ks * pow(max(dot(R, V), 0.0), material.shininess);
    let ambient = material.ka * light.ambient;
    let I = ambient + light.color * (diffuse + specular);
    return I * material.color;
}
