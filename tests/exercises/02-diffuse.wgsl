// The reference solution of exercise 2: the handout's listing, no 1/d.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambient = material.ka * light.ambient;
    let normalVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let diffuseLight = max(dot(normalVector, lightDir), 0.0);
    let diffuse = material.kd * diffuseLight * light.color;
    return (ambient + diffuse) * material.color;
}
