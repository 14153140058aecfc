// expect: pass
// C = colour ⊙ texel computed first and multiplied into each term, 1/d from inverseSqrt(dot(x, x)), terms returned specular first
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 텍스처 색 × 재질 색 = C
    let base = material.color * texel(fragment.uv);
    let toLight = light.position - fragment.position;
    let invD = inverseSqrt(dot(toLight, toLight));
    let L = toLight * invD;
    let N = normalize(fragment.normal);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let ambient = material.ka * light.ambient * base;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color * invD * base;
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess) * light.color * invD * base;
    return specular + diffuse + ambient;
}
