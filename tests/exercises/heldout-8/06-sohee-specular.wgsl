// expect: fail the texture multiplies the ambient and diffuse terms but not the specular one
// mistake on line 17: should be return (ambient + diffuse + specular) * tex * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let lightVec = light.position - fragment.position;
    let d = length(lightVec);
    let L = lightVec / d;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let tex = texel(fragment.uv);
    let ambient = light.ambient * material.ka;
    let diffuse = light.color * material.kd * max(dot(N, L), 0.0) / d;
    let specular = light.color * material.ks * pow(max(dot(V, R), 0.0), material.shininess) / d;
    // 하이라이트는 텍스처 없이 빛의 색 그대로
    return ((ambient + diffuse) * tex + specular) * material.color;
}
