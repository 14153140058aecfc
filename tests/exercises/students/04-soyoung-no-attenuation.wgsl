// expect: fail distance
// Soyoung resubmits her exercise 3 unchanged: no 1/d anywhere.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let beopseon = normalize(fragment.normal);
    let gwang = normalize(light.position - fragment.position);
    let siseon = normalize(fragment.view_position - fragment.position);
    let bansa = reflect(-gwang, beopseon);

    let jubyeon = material.ka * light.ambient;
    let nanbansa = material.kd * max(dot(beopseon, gwang), 0.0) * light.color;
    let jeongbansa = material.ks * pow(max(dot(siseon, bansa), 0.0), material.shininess) * light.color;
    return (jubyeon + nanbansa + jeongbansa) * material.color;
}
