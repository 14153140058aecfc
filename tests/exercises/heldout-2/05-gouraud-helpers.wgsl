// expect: pass
// Split into small helper functions; different parameter names (v, lt, mat).
#import phong_lab::exercise::{Fragment, Light, Material}

fn diffuse_factor(n: vec3<f32>, l: vec3<f32>) -> f32 {
    return max(dot(n, l), 0.0);
}

fn specular_factor(n: vec3<f32>, l: vec3<f32>, e: vec3<f32>, shininess: f32) -> f32 {
    return pow(max(dot(e, reflect(-l, n)), 0.0), shininess);
}

fn vertex_color(v: Fragment, lt: Light, mat: Material) -> vec3<f32> {
    let n = normalize(v.normal);
    let l = normalize(lt.position - v.position);
    let e = normalize(v.view_position - v.position);
    let inv_d = 1.0 / length(lt.position - v.position);
    let direct = lt.color * inv_d * (mat.kd * diffuse_factor(n, l) + mat.ks * specular_factor(n, l, e, mat.shininess));
    return saturate((mat.ka * lt.ambient + direct) * mat.color);
}
