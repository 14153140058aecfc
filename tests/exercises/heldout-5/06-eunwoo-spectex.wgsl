// expect: fail the texel multiplies only the ambient and diffuse terms (a LearnOpenGL diffuse map); the specular term gets the material colour alone
// mistake on line 17: should be return (ambient + diffuse + specular) * texColor * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let texColor = texel(fragment.uv);
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let ambient = material.ka * light.ambient;
    let diffuse = light.color / d * material.kd * max(dot(n, l), 0.0);
    let specular = light.color / d * material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    // 텍스처 = diffuse map
    return (ambient + diffuse) * texColor * material.color + specular * material.color;
}
