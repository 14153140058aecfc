// expect: pass
// Henry writes a cone helper with saturate() and folds the factor into Ip/d before the diffuse and specular terms.
#import phong_lab::exercise::{Fragment, Light, Material}

fn cone(l: vec3<f32>, light: Light) -> f32 {
    let cos_theta = dot(-l, light.direction);
    let epsilon = light.cos_inner - light.cos_outer;
    return saturate((cos_theta - light.cos_outer) / epsilon);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let lv = light.position - fragment.position;
    let d = length(lv);
    let l = lv / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = 2.0 * dot(n, l) * n - l;

    let ip = light.color / d * cone(l, light);
    let i = material.ka * light.ambient
          + ip * (material.kd * max(dot(n, l), 0.0)
                  + material.ks * pow(max(dot(v, r), 0.0), material.shininess));
    return i * material.color;
}
