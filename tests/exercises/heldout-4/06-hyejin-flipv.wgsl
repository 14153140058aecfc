// expect: fail the texture is read upside down (v flipped to 1 - v, the OpenGL habit)
// mistake on line 7: should be let uv = fragment.uv;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // OpenGL 실습 때처럼 이미지 위아래를 뒤집어서 읽는다
    let uv = vec2<f32>(fragment.uv.x, 1.0 - fragment.uv.y);
    let c = texel(uv) * material.color;
    let normalVector = normalize(fragment.normal);
    let lightVec = light.position - fragment.position;
    let dist = length(lightVec);
    let lightDir = lightVec / dist;
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) / dist * light.color;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) / dist * light.color;
    return (ambient + diffuse + specular) * c;
}
