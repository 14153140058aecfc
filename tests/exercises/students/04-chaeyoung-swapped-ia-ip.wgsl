// expect: fail ip
// Chaeyoung mixes up the two light fields: light.color for the ambient term, light.ambient for diffuse and specular.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ia = light.color;
    let ip = light.ambient;

    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let d = distance(light.position, fragment.position);

    let intensity = material.ka * ia
                  + (ip / d) * (material.kd * max(dot(n, l), 0.0)
                                + material.ks * pow(max(dot(v, r), 0.0), material.shininess));
    return intensity * material.color;
}
