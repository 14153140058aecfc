// expect: fail the light intensity I is clamped to 0…1 before it is multiplied by the colour C
// mistake on line 16: should be let intensity = ambient + diffuse + specular;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let ambient = material.ka * light.ambient;
    let diffuse = light.color / d * material.kd * max(dot(n, l), 0.0);
    let specular = light.color / d * material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    // 빛의 세기는 0~1 사이로 제한
    let intensity = clamp(ambient + diffuse + specular, vec3<f32>(0.0), vec3<f32>(1.0));
    return intensity * material.color;
}
