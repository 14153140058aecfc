// expect: pass
// Sungmin moves his exercise 4 code into vertex_color unchanged: the full formula with Ip/d per vertex.
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 정점마다 조명 계산 (구로 셰이딩)
    let normal = normalize(vertex.normal);
    let to_light = light.position - vertex.position;
    let geori = length(to_light);
    let light_dir = to_light / geori;
    let view_dir = normalize(vertex.view_position - vertex.position);
    let reflect_dir = reflect(-light_dir, normal);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normal, light_dir), 0.0) * light.color / geori;
    let specular = material.ks * pow(max(dot(view_dir, reflect_dir), 0.0), material.shininess) * light.color / geori;
    return (ambient + diffuse + specular) * material.color;
}
