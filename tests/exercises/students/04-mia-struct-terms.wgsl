// expect: pass
// Mia keeps the three terms in a struct built by a helper and sums them at the end.
#import phong_lab::exercise::{Fragment, Light, Material}

struct Terms {
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

fn phong_terms(p: vec3<f32>, nrm: vec3<f32>, eye: vec3<f32>, light: Light, material: Material) -> Terms {
    let n = normalize(nrm);
    let to_light = light.position - p;
    let dist = length(to_light);
    let l = to_light / dist;
    let v = normalize(eye - p);
    let r = reflect(-l, n);
    let ip = light.color / dist;

    var t: Terms;
    t.ambient = material.ka * light.ambient;
    t.diffuse = material.kd * max(dot(n, l), 0.0) * ip;
    t.specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * ip;
    return t;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let t = phong_terms(fragment.position, fragment.normal, fragment.view_position, light, material);
    return (t.ambient + t.diffuse + t.specular) * material.color;
}
