// expect: fail the texture is read at (v, u) instead of (u, v), so the image comes out transposed
// mistake on line 16: should be let C = texel(fragment.uv) * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn phong_intensity(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    return material.ka * light.ambient + light.color / d * (material.kd * max(dot(n, l), 0.0) + material.ks * pow(max(dot(v, r), 0.0), material.shininess));
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let C = texel(fragment.uv.yx) * material.color;
    return phong_intensity(fragment, light, material) * C;
}
