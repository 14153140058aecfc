// expect: fail blinn
// Finn's spot light uses the Blinn half vector, pow(N.H, n), instead of pow(V.R, n).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = toLight / d;
    let V = normalize(fragment.view_position - fragment.position);
    let H = normalize(L + V);

    let cosTheta = dot(-L, light.direction);
    let cone = clamp((cosTheta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(N, H), 0.0), material.shininess);
    return (ambient + cone * (light.color / d) * (diffuse + specular)) * material.color;
}
