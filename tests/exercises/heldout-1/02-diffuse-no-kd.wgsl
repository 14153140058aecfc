// expect: fail diffuse
// Like the handout's listing, which has no Kd, the diffuse term is not scaled by material.kd.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let diffuseLight = max(dot(normalVector, lightDir), 0.0);
    let diffuse = diffuseLight * light.color;
    let ambient = material.ka * light.ambient;
    return (ambient + diffuse) * material.color;
}
