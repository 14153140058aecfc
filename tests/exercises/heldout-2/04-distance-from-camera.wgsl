// expect: fail distance
// Measured d from the camera instead of the light: length(viewPos - FragPos).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let d = length(fragment.view_position - fragment.position);
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (material.ka * light.ambient + (light.color / d) * (diffuse + specular)) * material.color;
}
