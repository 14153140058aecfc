// expect: pass
// 1/d as a multiplied factor, the cone computed last and clamped as min(max(t, 0), 1), ambient added at the end
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    let invDist = 1.0 / length(toLight);
    let lightDir = toLight * invDist;
    let normal = normalize(fragment.normal);
    let eyeDir = normalize(fragment.view_position - fragment.position);
    let diffuse = material.kd * max(0.0, dot(normal, lightDir));
    let reflectDir = reflect(-lightDir, normal);
    let specular = material.ks * pow(max(dot(eyeDir, reflectDir), 0.0), material.shininess);
    // 원뿔 안/밖 판정 (각도 대신 cos 값으로 비교)
    let cosAngle = dot(-lightDir, light.direction);
    let t = (cosAngle - light.cos_outer) / (light.cos_inner - light.cos_outer);
    let spot = min(max(t, 0.0), 1.0);
    let direct = light.color * invDist * spot * (diffuse + specular);
    return (direct + light.ambient * material.ka) * material.color;
}
