// expect: fail the ambient term uses the light colour Ip (light.color) instead of Ia
// mistake on line 7: should be let ambient = ambientStrength * light.ambient;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambientStrength = material.ka;            // 주변 조명 계수
    let ambient = ambientStrength * light.color;  // 주변 조명 값 (강의 코드: ambientLight * lightColor)
    return ambient * material.color;
}
