// expect: fail texture
// Hyunwoo flips v as he had to in his OpenGL lab, reading the texel at (u, 1 - v).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // OpenGL 처럼 v 뒤집기
    let uv = vec2(fragment.uv.x, 1.0 - fragment.uv.y);
    let saek = texel(uv) * material.color;

    let beopseon = normalize(fragment.normal);
    let gwang_vec = light.position - fragment.position;
    let geori = length(gwang_vec);
    let gwang = normalize(gwang_vec);
    let siseon = normalize(fragment.view_position - fragment.position);
    let bansa = reflect(-gwang, beopseon);

    let jubyeon = material.ka * light.ambient;
    let nanbansa = material.kd * max(dot(beopseon, gwang), 0.0) * light.color / geori;
    let jeongbansa = material.ks * pow(max(dot(siseon, bansa), 0.0), material.shininess) * light.color / geori;
    return (jubyeon + nanbansa + jeongbansa) * saek;
}
