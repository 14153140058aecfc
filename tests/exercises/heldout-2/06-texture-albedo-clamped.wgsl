// expect: pass
// Names it albedo, computes the lighting in a helper, clamps the final pixel.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn intensity(p: vec3<f32>, nrm: vec3<f32>, eye: vec3<f32>, light: Light, m: Material) -> vec3<f32> {
    let to_light = light.position - p;
    let d = length(to_light);
    let l = to_light / d;
    let n = normalize(nrm);
    let v = normalize(eye - p);
    let r = reflect(-l, n);
    let diff = m.kd * max(dot(n, l), 0.0);
    let spec = m.ks * pow(max(dot(v, r), 0.0), m.shininess);
    return m.ka * light.ambient + light.color * (diff + spec) / d;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let albedo = material.color * texel(fragment.uv);
    let i = intensity(fragment.position, fragment.normal, fragment.view_position, light, material);
    return clamp(i * albedo, vec3<f32>(0.0), vec3<f32>(1.0));
}
