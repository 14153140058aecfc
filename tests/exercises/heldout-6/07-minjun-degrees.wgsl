// expect: fail cos_inner and cos_outer are treated as angles in degrees and passed through cos(radians()) again
// mistake on line 12: should be let edge = vec2<f32>(light.cos_inner, light.cos_outer);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normalVector = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let lightDir = toLight / d;
    let spotDir = light.direction;
    // 안쪽/바깥쪽 원뿔 각 (GL_SPOT_CUTOFF 처럼 도 단위)
    let edge = cos(radians(vec2<f32>(light.cos_inner, light.cos_outer)));
    let theta = dot(-lightDir, spotDir);
    let intensity = clamp((theta - edge.y) / (edge.x - edge.y), 0.0, 1.0);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normalVector);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(normalVector, lightDir), 0.0) * light.color;
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess) * light.color;
    return (ambient + (diffuse + specular) * intensity / d) * material.color;
}
