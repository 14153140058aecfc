// expect: fail light
// Sora subtracts the wrong way round, so L points from the light to the surface.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 법선, 광원 방향
    let beopseon = normalize(fragment.normal);
    let gwangwon = normalize(fragment.position - light.position);
    let nanbansa = material.kd * max(dot(beopseon, gwangwon), 0.0) * light.color;
    let jubyeon = material.ka * light.ambient;
    return (jubyeon + nanbansa) * material.color;
}
