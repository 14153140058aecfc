// expect: fail N·L is not clamped with max(·, 0), so the back side goes below the ambient level
// mistake on line 9: should be let cos_theta = max(dot(n, to_light), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let to_light = normalize(light.position - fragment.position);
    // 램버트 코사인 법칙: cos(theta) = N . L
    let cos_theta = dot(n, to_light);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * cos_theta * light.color;
    return (ambient + diffuse) * material.color;
}
