// expect: pass
// Exercise 7: spot cone with saturate, as in the lecture.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = toLight / d;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);

    let theta = dot(-L, light.direction);
    let epsilon = light.cos_inner - light.cos_outer;
    let spot = saturate((theta - light.cos_outer) / epsilon);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    let I = ambient + spot * (light.color / d) * (diffuse + specular);
    return I * material.color;
}
