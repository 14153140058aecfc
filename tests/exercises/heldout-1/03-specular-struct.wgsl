// expect: pass
// Organised with a struct of the three terms and small helpers.
#import phong_lab::exercise::{Fragment, Light, Material}

struct Terms {
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

fn phong_terms(p: vec3<f32>, n_in: vec3<f32>, eye: vec3<f32>, lt: Light, m: Material) -> Terms {
    let n = normalize(n_in);
    let l = normalize(lt.position - p);
    let v = normalize(eye - p);
    let r = reflect(-l, n);
    var t: Terms;
    t.ambient = m.ka * lt.ambient;
    t.diffuse = m.kd * max(dot(n, l), 0.0) * lt.color;
    t.specular = m.ks * pow(max(dot(v, r), 0.0), m.shininess) * lt.color;
    return t;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let t = phong_terms(fragment.position, fragment.normal, fragment.view_position, light, material);
    return (t.ambient + t.diffuse + t.specular) * material.color;
}
