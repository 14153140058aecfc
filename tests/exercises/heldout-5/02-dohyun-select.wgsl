// expect: pass
// inverseSqrt for the unit vectors, select() instead of max, the colour distributed over both terms
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let nrm = fragment.normal * inverseSqrt(dot(fragment.normal, fragment.normal));
    let toward = light.position - fragment.position;
    let dir = toward * inverseSqrt(dot(toward, toward));
    let cosine = dot(nrm, dir);
    let lambert = select(0.0, cosine, cosine > 0.0);
    let col = material.color;
    return col * light.ambient * material.ka + col * light.color * (material.kd * lambert);
}
