// expect: fail texture
// Ella samples the texture with the coordinates swapped, texel(uv.yx).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let d = distance(light.position, fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);

    let I = material.ka * light.ambient
          + (light.color / d) * (material.kd * max(dot(n, l), 0.0)
                                 + material.ks * pow(max(dot(v, r), 0.0), material.shininess));
    let C = texel(fragment.uv.yx) * material.color;
    return I * C;
}
