// expect: fail the light direction points from the light to the surface instead of towards the light
// mistake on line 8: should be let lightDir = normalize(light.position - fragment.position);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambient = material.ka * light.ambient;
    let norm = normalize(fragment.normal);
    let lightDir = normalize(fragment.position - light.position);
    let diff = max(dot(norm, lightDir), 0.0);
    let diffuse = material.kd * diff * light.color;
    return (ambient + diffuse) * material.color;
}
