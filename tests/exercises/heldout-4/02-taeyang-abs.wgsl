// expect: fail abs(N·L) instead of max(N·L, 0): the side facing away from the light is lit too
// mistake on line 9: should be let cosTheta = max(dot(normalVector, lightDir), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    // 음수가 나오면 안 되니까 절댓값을 취한다
    let cosTheta = abs(dot(normalVector, lightDir));
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * cosTheta * light.color;
    return (ambient + diffuse) * material.color;
}
