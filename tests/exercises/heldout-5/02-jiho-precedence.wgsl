// expect: fail missing parentheses: only the diffuse term is multiplied by the object colour, the ambient term is not
// mistake on line 11: should be return (ambient + diffuse) * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let diffuseLight = max(dot(normalVector, lightDir), 0.0);
    let diffuse = diffuseLight * material.kd * light.color;
    let ambient = material.ka * light.ambient;
    return ambient + diffuse * material.color;
}
