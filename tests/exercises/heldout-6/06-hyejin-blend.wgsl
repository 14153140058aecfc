// expect: fail C mixes the texel and the material colour half and half instead of multiplying them
// mistake on line 7: should be let surface = texel(fragment.uv) * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 텍스처와 재질 색을 합성
    let surface = mix(material.color, texel(fragment.uv), 0.5);
    let N = normalize(fragment.normal);
    let P2L = light.position - fragment.position;
    let dist = length(P2L);
    let L = P2L / dist;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0);
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (ambient + light.color * (diffuse + specular) / dist) * surface;
}
