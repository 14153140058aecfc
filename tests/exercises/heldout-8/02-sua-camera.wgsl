// expect: fail the light direction is computed from the camera's position instead of the light's
// mistake on line 7: should be let lightVec = light.position - fragment.position;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normal = normalize(fragment.normal);
    let lightVec = fragment.view_position - fragment.position;
    let lightDir = normalize(lightVec);
    let ndl = max(0.0, dot(normal, lightDir));
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * ndl * light.color;
    return material.color * (diffuse + ambient);
}
