// expect: fail u and v swapped when reading the texture (texel(uv.yx))
// mistake on line 7: should be let tex = texel(fragment.uv);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 텍스처 좌표: (행, 열) 순서로 읽기
    let tex = texel(fragment.uv.yx);
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let i = material.ka * light.ambient
        + light.color / d * (material.kd * max(dot(n, l), 0.0) + material.ks * pow(max(dot(v, r), 0.0), material.shininess));
    return i * (tex * material.color);
}
