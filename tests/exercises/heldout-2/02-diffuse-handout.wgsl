// expect: pass
// Handout names translated line by line: normalVector, lightDir, diffuseLight.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambient = material.ka * light.ambient;
    let normalVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let diffuseLight = max(dot(normalVector, lightDir), 0.0);
    let diffuse = material.kd * diffuseLight * light.color;
    let result = (ambient + diffuse) * material.color;
    return result;
}
