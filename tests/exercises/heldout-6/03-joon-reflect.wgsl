// expect: fail R is computed as reflect(L, N) instead of reflect(-L, N)
// mistake on line 14: should be let reflectDir = reflect(-lightDir, normalVector);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambientLight = material.ka;
    let ambient = ambientLight * light.ambient;
    let normalVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let diffuseLight = max(dot(normalVector, lightDir), 0.0);
    let diffuse = material.kd * diffuseLight * light.color;
    let shininess = material.shininess;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(lightDir, normalVector);
    let specularLight = pow(max(dot(viewDir, reflectDir), 0.0), shininess);
    let specular = material.ks * specularLight * light.color;
    return (ambient + diffuse + specular) * material.color;
}
