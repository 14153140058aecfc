// expect: fail max
// Mateo uses dot(N, L) directly, so faces turned away from the light get a negative diffuse term.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normal = normalize(fragment.normal);
    let to_light = normalize(light.position - fragment.position);
    let lambert = dot(normal, to_light);
    var colour = material.ka * light.ambient;
    colour += material.kd * lambert * light.color;
    return colour * material.color;
}
