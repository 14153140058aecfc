// expect: pass
// Keeps the three terms in a local struct and sums them; clamps the final colour.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

struct Terms {
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

fn phong_terms(p: vec3<f32>, nrm: vec3<f32>, eye: vec3<f32>, light: Light, material: Material) -> Terms {
    let n = normalize(nrm);
    let l = normalize(light.position - p);
    let v = normalize(eye - p);
    let r = reflect(-l, n);
    var t: Terms;
    t.ambient = material.ka * light.ambient;
    t.diffuse = material.kd * max(dot(n, l), 0.0) * light.color;
    t.specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color;
    return t;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let t = phong_terms(fragment.position, fragment.normal, fragment.view_position, light, material);
    return clamp((t.ambient + t.diffuse + t.specular) * material.color, vec3(0.0), vec3(1.0));
}
