// expect: fail normal
// Normalized N only for reflect(); the diffuse N.L uses the raw interpolated fragment.normal.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = normalize(toLight);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, normalize(fragment.normal));
    let cosTheta = dot(-L, light.direction);
    let factor = clamp((cosTheta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(fragment.normal, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (ambient + factor * light.color / d * (diffuse + specular)) * material.color;
}
