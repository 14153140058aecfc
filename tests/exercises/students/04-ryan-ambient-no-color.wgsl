// expect: fail color
// Ryan multiplies only the diffuse and specular part by C and adds the ambient term uncoloured.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let Lv = light.position - fragment.position;
    let d = length(Lv);
    let L = Lv / d;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);

    let direct = (light.color / d) * (material.kd * max(dot(N, L), 0.0)
                                      + material.ks * pow(max(dot(V, R), 0.0), material.shininess));
    return material.ka * light.ambient + direct * material.color;
}
