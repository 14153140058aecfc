// expect: fail the texture is read at (u, 1 − v), flipped vertically as in OpenGL, instead of at uv
// mistake on line 16: should be let objectColor = texel(fragment.uv) * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let lightDir = normalize(toLight);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / d;
    // OpenGL 처럼 텍스처 좌표의 v 를 뒤집는다
    let objectColor = texel(vec2<f32>(fragment.uv.x, 1.0 - fragment.uv.y)) * material.color;
    return (ambient + diffuse + specular) * objectColor;
}
