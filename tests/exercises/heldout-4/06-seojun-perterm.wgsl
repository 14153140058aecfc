// expect: pass
// 실습 6: 텍스처 매핑 - C = texel(uv) ⊙ 재질 색, 모든 항에 곱한다
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let albedo = material.color * texel(fragment.uv);   // 텍스처 색 * 객체 색

    let N = normalize(fragment.normal);
    let toL = light.position - fragment.position;
    let d = length(toL);
    let L = normalize(toL);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);

    let ambient = material.ka * light.ambient * albedo;
    let diffuse = (material.kd / d) * max(dot(N, L), 0.0) * light.color * albedo;
    let specular = (material.ks / d) * pow(max(dot(V, R), 0.0), material.shininess) * light.color * albedo;
    return ambient + diffuse + specular;
}
