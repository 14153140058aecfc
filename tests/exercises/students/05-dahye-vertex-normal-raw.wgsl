// expect: fail normal
// Dahye reasons that a vertex's normal is not interpolated yet and skips normalize(vertex.normal).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 정점 법선은 보간 전이라 정규화 안 해도 됨
    let beopseon = vertex.normal;
    let gwang_vec = light.position - vertex.position;
    let geori = length(gwang_vec);
    let gwang = gwang_vec / geori;
    let siseon = normalize(vertex.view_position - vertex.position);
    let bansa = reflect(-gwang, beopseon);

    let nanbansa = material.kd * max(dot(beopseon, gwang), 0.0);
    let jeongbansa = material.ks * pow(max(dot(siseon, bansa), 0.0), material.shininess);
    let i = material.ka * light.ambient + light.color / geori * (nanbansa + jeongbansa);
    return i * material.color;
}
