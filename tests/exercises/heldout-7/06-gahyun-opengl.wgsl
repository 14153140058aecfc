// expect: fail the texture is read at (u, 1 − v), flipped upside down as for OpenGL
// mistake on line 7: should be let uv = fragment.uv;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // OpenGL은 텍스처 좌표의 원점이 왼쪽 아래
    let uv = vec2<f32>(fragment.uv.x, 1.0 - fragment.uv.y);
    let c = texel(uv) * material.color;
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let lit = light.color / d;
    let i = material.ka * light.ambient + lit * (material.kd * max(dot(n, l), 0.0) + material.ks * pow(max(dot(v, r), 0.0), material.shininess));
    return i * c;
}
