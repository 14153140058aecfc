// expect: fail L points from the light to the surface (sign reversed)
// mistake on line 7: should be let L = normalize(light.position - fragment.position);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(fragment.position - light.position);
    let diff = max(dot(N, L), 0.0);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * diff * light.color;
    return (ambient + diffuse) * material.color;
}
