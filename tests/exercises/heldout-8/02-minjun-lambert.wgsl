// expect: pass
// N·L written dot(L, N) and clamped with select, the normal normalized with inverseSqrt, diffuse before ambient
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = fragment.normal * inverseSqrt(dot(fragment.normal, fragment.normal));
    let L = normalize(light.position - fragment.position);
    let NdotL = dot(L, N);
    let lambert = select(0.0, NdotL, NdotL > 0.0);
    // 산란 + 주변
    let I = light.color * (material.kd * lambert) + light.ambient * material.ka;
    return material.color * I;
}
