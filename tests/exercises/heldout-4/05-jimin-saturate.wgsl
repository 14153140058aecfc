// expect: pass
// 실습 5: 고라우드 셰이딩 - 버텍스마다 전체 조명 공식을 계산 (색이 보간된다)
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 버텍스에서의 N, L, V, R
    let normal_v = normalize(vertex.normal);
    let light_vec = light.position - vertex.position;
    let dist = length(light_vec);
    let light_dir = normalize(light_vec);
    let view_dir = normalize(vertex.view_position - vertex.position);
    let refl_dir = reflect(-light_dir, normal_v);

    let ip = light.color * (1.0 / dist);                 // Ip / d
    let diffuse = ip * material.kd * saturate(dot(normal_v, light_dir));
    let specular = ip * material.ks * pow(saturate(dot(view_dir, refl_dir)), material.shininess);
    let ambient = material.ka * light.ambient;
    return material.color * (ambient + diffuse + specular);
}
