// expect: fail the cone uses smoothstep between the two cosines instead of the linear ramp, so the soft edge has the wrong shape
// mistake on line 12: should be let cone = clamp((cosAngle - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normal = normalize(fragment.normal);
    let surfaceToLight = light.position - fragment.position;
    let dist = length(surfaceToLight);
    let lightDir = surfaceToLight / dist;
    let cosAngle = dot(light.direction, -lightDir);
    // 가장자리를 부드럽게
    let cone = smoothstep(light.cos_outer, light.cos_inner, cosAngle);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflectDir = reflect(-lightDir, normal);
    let diffuse = material.kd * max(dot(normal, lightDir), 0.0);
    let specular = material.ks * pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    let ambient = material.ka * light.ambient;
    return (ambient + light.color * (cone / dist) * (diffuse + specular)) * material.color;
}
