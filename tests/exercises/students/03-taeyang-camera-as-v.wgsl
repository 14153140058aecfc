// expect: fail view
// Taeyang normalizes the camera's position itself and uses that as V, forgetting to subtract FragPos.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let beopseon = normalize(fragment.normal);
    let bit = normalize(light.position - fragment.position);
    // 시선 벡터
    let siseon = normalize(fragment.view_position);
    let bansa = reflect(-bit, beopseon);

    let jubyeon = material.ka * light.ambient;
    let nanbansa = material.kd * max(dot(beopseon, bit), 0.0) * light.color;
    let jeongbansa = material.ks * pow(max(dot(siseon, bansa), 0.0), material.shininess) * light.color;
    return (jubyeon + nanbansa + jeongbansa) * material.color;
}
