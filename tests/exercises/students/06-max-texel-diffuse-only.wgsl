// expect: fail texture
// Max treats the texture as a diffuse map and multiplies texel(uv) into the diffuse term only.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normal = normalize(fragment.normal);
    let lightVec = light.position - fragment.position;
    let dist = length(lightVec);
    let lightDir = lightVec / dist;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normal);

    let albedo = texel(fragment.uv);
    let ambient = material.ka * light.ambient;
    let diffuse = albedo * material.kd * max(dot(normal, lightDir), 0.0) * light.color / dist;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / dist;
    return (ambient + diffuse + specular) * material.color;
}
