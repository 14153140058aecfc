// expect: fail cone
// Seungwoo computes the linear step but forgets to clamp it, so it exceeds 1 inside and goes negative outside.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let beopseon = normalize(fragment.normal);
    let gwang_vec = light.position - fragment.position;
    let geori = length(gwang_vec);
    let gwang = gwang_vec / geori;
    let siseon = normalize(fragment.view_position - fragment.position);
    let bansa = reflect(-gwang, beopseon);

    let cos_theta = dot(-gwang, light.direction);
    let kkokji = (cos_theta - light.cos_outer) / (light.cos_inner - light.cos_outer);

    let jubyeon = material.ka * light.ambient;
    let nanbansa = material.kd * max(dot(beopseon, gwang), 0.0);
    let jeongbansa = material.ks * pow(max(dot(siseon, bansa), 0.0), material.shininess);
    return (jubyeon + kkokji * light.color / geori * (nanbansa + jeongbansa)) * material.color;
}
