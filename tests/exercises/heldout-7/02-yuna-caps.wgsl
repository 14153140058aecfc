// expect: fail the interpolated normal is used without normalizing it
// mistake on line 6: should be let N = normalize(fragment.normal);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = fragment.normal;
    let L = normalize(light.position - fragment.position);
    let NdotL = max(dot(N, L), 0.0);
    let Ia = material.ka * light.ambient;
    let Id = material.kd * NdotL * light.color;
    return (Ia + Id) * material.color;
}
