// expect: pass
// per-vertex formula with a precomputed 1/d, capitalised vector names, the colour accumulated in a var with Korean comments
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 고라우드 셰이딩: 버텍스마다 전체 조명 공식을 계산한다
    let N = normalize(vertex.normal);
    let lightVec = light.position - vertex.position;
    let inv_d = 1.0 / length(lightVec);
    let L = lightVec * inv_d;
    let V = normalize(vertex.view_position - vertex.position);
    let R = reflect(-L, N);
    var color = material.ka * light.ambient;                                                    // 주변 조명
    color += light.color * inv_d * material.kd * max(dot(N, L), 0.0);                            // 산란 반사
    color += light.color * inv_d * material.ks * pow(max(dot(V, R), 0.0), material.shininess);   // 거울 반사
    return color * material.color;
}
