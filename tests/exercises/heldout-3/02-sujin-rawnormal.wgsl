// expect: fail interpolated normal used without normalizing it
// mistake on line 6: should be let norm = normalize(fragment.normal);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = fragment.normal;
    let lightDir = normalize(light.position - fragment.position);
    let diff = max(dot(norm, lightDir), 0.0);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * diff * light.color;
    return (ambient + diffuse) * material.color;
}
