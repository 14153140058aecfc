// expect: pass
// The handout's specular listing ported to WGSL, with Ka, Kd, Ks from the material.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambient = material.ka * light.ambient;

    let normVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let diffuseLight = max(dot(normVector, lightDir), 0.0);
    let diffuse = material.kd * diffuseLight * light.color;

    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normVector);
    var specularLight = max(dot(viewDir, reflectDir), 0.0);
    specularLight = pow(specularLight, material.shininess);
    let specular = material.ks * specularLight * light.color;

    return (ambient + diffuse + specular) * material.color;
}
