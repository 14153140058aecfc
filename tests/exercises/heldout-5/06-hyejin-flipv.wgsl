// expect: fail the texture is read at (u, 1 − v), the OpenGL flip, instead of at uv
// mistake on line 15: should be let tex = texel(fragment.uv);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let lightDir = toLight / d;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color / d;
    // OpenGL은 텍스처 원점이 왼쪽 아래라서 v를 뒤집는다
    let tex = texel(vec2<f32>(fragment.uv.x, 1.0 - fragment.uv.y));
    let ambient = material.ka * light.ambient;
    return (ambient + diffuse + specular) * tex * material.color;
}
