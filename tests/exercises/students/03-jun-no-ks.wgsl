// expect: fail specular
// Jun follows the listing (which has Ks = 1) and leaves Ks out of the specular term.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);

    var specularLight = max(dot(v, r), 0.0);
    specularLight = pow(specularLight, material.shininess);
    let specular = specularLight * light.color;

    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color;
    let ambient = material.ka * light.ambient;
    return (ambient + diffuse + specular) * material.color;
}
