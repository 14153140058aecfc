// expect: fail no max(·, 0) on V·R before pow (negative base gives NaN / black patches)
// mistake on line 13: should be let specFactor = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let lightDir = toLight / d;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let diffFactor = max(dot(normalVector, lightDir), 0.0);
    let specFactor = pow(dot(viewDir, reflectDir), material.shininess);   // (V·R)^n
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * diffFactor * light.color / d;
    let specular = material.ks * specFactor * light.color / d;
    return (ambient + diffuse + specular) * material.color;
}
