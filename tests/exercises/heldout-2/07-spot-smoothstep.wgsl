// expect: fail cone
// Used smoothstep(cos_outer, cos_inner, cosθ) from a tutorial instead of the linear clamp.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let d = length(light.position - fragment.position);
    let spot = smoothstep(light.cos_outer, light.cos_inner, dot(-l, light.direction));
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (material.ka * light.ambient + spot * (light.color / d) * (diffuse + specular)) * material.color;
}
