// expect: pass
// Exercise 7: romanized names, a cone helper, one division by d at the end.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn wonppul(bit: vec3<f32>, chuk: vec3<f32>, an: f32, bakk: f32) -> f32 {
    // bit: point -> light (unit), chuk: the spot's axis
    let gakdo = dot(-bit, chuk);
    return clamp((gakdo - bakk) / (an - bakk), 0.0, 1.0);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let beopseon = normalize(fragment.normal);
    let chai = light.position - fragment.position;
    let geori = length(chai);
    let bit = chai / geori;
    let siseon = normalize(fragment.view_position - fragment.position);
    let bansa = reflect(-bit, beopseon);
    let nanbansa = material.kd * max(dot(beopseon, bit), 0.0);
    let jeongbansa = material.ks * pow(max(dot(siseon, bansa), 0.0), material.shininess);
    let gangdo = wonppul(bit, light.direction, light.cos_inner, light.cos_outer);
    let jikjeop = light.color * (gangdo * (nanbansa + jeongbansa));
    return (material.ka * light.ambient + jikjeop / geori) * material.color;
}
