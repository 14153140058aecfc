// expect: fail light
// LearnOpenGL directional-light habit: L = -light.direction instead of the direction to the light position.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightDir = normalize(-light.direction);
    let diff = max(dot(norm, lightDir), 0.0);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * diff * light.color;
    return (ambient + diffuse) * material.color;
}
