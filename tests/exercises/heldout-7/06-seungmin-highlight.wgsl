// expect: fail the specular term is added after the texture colour instead of being multiplied by C
// mistake on line 17: should be return (ambient + diffuse + specular) * tex;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let tex = texel(fragment.uv) * material.color;
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color / d;
    // 하이라이트는 빛의 색 그대로
    return (ambient + diffuse) * tex + specular;
}
