// expect: pass
// Exercise 2: ambient + diffuse (variable names in romanized Korean).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let beopseon = normalize(fragment.normal);
    let gwangwon = normalize(light.position - fragment.position);
    let hwangyeong = material.ka * light.ambient;
    let nanbansa = material.kd * max(dot(beopseon, gwangwon), 0.0) * light.color;
    return (hwangyeong + nanbansa) * material.color;
}
