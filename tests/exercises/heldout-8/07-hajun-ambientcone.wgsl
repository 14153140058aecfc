// expect: fail the cone factor multiplies the ambient term too, so outside the cone even the ambient light is gone
// mistake on line 18: should be return (ambient + (diffuse + specular) * cone) * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let L = toLight / d;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let cosTheta = dot(-L, light.direction);
    let cone = clamp((cosTheta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0, 1.0);
    let ambient = material.ka * light.ambient;
    let diffuse = light.color / d * material.kd * max(dot(N, L), 0.0);
    let specular = light.color / d * material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    // 스포트라이트 세기 적용
    return (ambient + diffuse + specular) * cone * material.color;
}
