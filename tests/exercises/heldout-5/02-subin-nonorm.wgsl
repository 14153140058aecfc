// expect: fail the interpolated normal is used without normalize()
// mistake on line 7: should be let N = normalize(fragment.normal);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 노멀 벡터
    let N = fragment.normal;
    // 조명 방향 (단위 벡터)
    let L = normalize(light.position - fragment.position);
    let ambient = light.ambient * material.ka;
    let diffuse = light.color * material.kd * max(dot(N, L), 0.0);
    return material.color * (ambient + diffuse);
}
