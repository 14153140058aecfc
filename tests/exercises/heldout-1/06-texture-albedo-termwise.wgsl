// expect: pass
// Multiplies each term by the same albedo (texel * colour) separately; same result as I * C.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(frag: Fragment, light: Light, mat: Material) -> vec3<f32> {
    let albedo = mat.color * texel(frag.uv);   // 텍스처 색 * 재질 색
    let dist = distance(light.position, frag.position);
    let n = normalize(frag.normal);
    let l = normalize(light.position - frag.position);
    let v = normalize(frag.view_position - frag.position);
    let r = reflect(-l, n);
    let amb = mat.ka * light.ambient * albedo;
    let dif = (light.color / dist) * mat.kd * max(dot(n, l), 0.0) * albedo;
    let spe = (light.color / dist) * mat.ks * pow(max(dot(v, r), 0.0), mat.shininess) * albedo;
    return amb + dif + spe;
}
