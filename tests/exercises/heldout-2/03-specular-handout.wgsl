// expect: pass
// The handout's Phong listing ported to WGSL with Ka, Kd, Ks added; no 1/d.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normVector = normalize(fragment.normal);
    let lightDir = normalize(light.position - fragment.position);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normVector);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normVector, lightDir), 0.0) * light.color;
    var specularLight = max(dot(viewDir, reflectDir), 0.0);
    specularLight = pow(specularLight, material.shininess);
    let specular = material.ks * specularLight * light.color;

    return (ambient + diffuse + specular) * material.color;
}
