// expect: fail view
// Sam computes the view vector as position minus camera, so V points away from the eye.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normal = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.position - fragment.view_position);
    let reflectDir = reflect(-lightDir, normal);

    let diffuse = material.kd * max(dot(normal, lightDir), 0.0);
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let ambient = material.ka * light.ambient;
    return (ambient + (diffuse + specular) * light.color) * material.color;
}
