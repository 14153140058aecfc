// expect: fail blinn
// Owen's Gouraud shader uses the Blinn-Phong half vector, N.H, for the highlight.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vtx: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normal = normalize(vtx.normal);
    let lightVec = light.position - vtx.position;
    let dist = length(lightVec);
    let lightDir = lightVec / dist;
    let viewDir = normalize(vtx.view_position - vtx.position);
    let halfway = normalize(lightDir + viewDir);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normal, lightDir), 0.0);
    let specular = material.ks * pow(max(dot(normal, halfway), 0.0), material.shininess);
    return (ambient + light.color * (diffuse + specular) / dist) * material.color;
}
