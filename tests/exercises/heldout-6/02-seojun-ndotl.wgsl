// expect: fail N·L is not clamped with max(·, 0), so the back side goes darker than ambient
// mistake on line 11: should be let NdotL = max(dot(N, L), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 주변 조명
    let ambient = light.ambient * material.ka;
    // 산란 반사
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let NdotL = dot(N, L);
    let diffuse = light.color * material.kd * NdotL;
    return (ambient + diffuse) * material.color;
}
