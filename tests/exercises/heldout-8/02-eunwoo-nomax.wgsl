// expect: fail N·L is not clamped at 0, so on the back side the negative diffuse term darkens the ambient light
// mistake on line 10: should be let diffuseLight = max(dot(n, l), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let ambient = material.ka * light.ambient;
    // 산란반사
    let diffuseLight = dot(n, l);
    let diffuse = diffuseLight * material.kd * light.color;
    return (ambient + diffuse) * material.color;
}
