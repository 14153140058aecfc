// expect: fail the interpolated normal is used in N·L without normalizing it
// mistake on line 9: should be let cosTheta = max(dot(normalize(fragment.normal), toLight), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 조명 방향 (단위 벡터)
    let toLight = normalize(light.position - fragment.position);
    // 램버트 코사인 법칙
    let cosTheta = max(dot(fragment.normal, toLight), 0.0);
    let amb = light.ambient * material.ka;
    let dif = light.color * material.kd * cosTheta;
    return (amb + dif) * material.color;
}
