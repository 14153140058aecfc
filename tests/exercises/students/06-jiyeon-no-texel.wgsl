// expect: fail texture
// Jiyeon resubmits exercise 4 unchanged and never reads the texture.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let Lv = light.position - fragment.position;
    let d = length(Lv);
    let L = Lv / d;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess) * light.color / d;
    return (ambient + diffuse + specular) * material.color;
}
