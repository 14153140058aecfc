// expect: fail the reflection uses the raw interpolated normal instead of the normalized one, so R is off where the normal is shorter than 1
// mistake on line 11: should be let R = reflect(-L, N);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let ambient = material.ka * light.ambient;
    // 빛의 반사 방향
    let R = reflect(-L, fragment.normal);
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (ambient + (diffuse + specular) * light.color) * material.color;
}
