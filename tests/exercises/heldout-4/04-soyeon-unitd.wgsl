// expect: fail d is the length of the already normalized L (always 1), so nothing falls off
// mistake on line 8: should be let d = length(light.position - fragment.position);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    let d = length(l);                                  // 표면에서 광원까지의 거리
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let ip = light.color / d;                           // Ip / d
    let diffuse = ip * material.kd * max(dot(n, l), 0.0);
    let specular = ip * material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    let ambient = material.ka * light.ambient;
    return (ambient + diffuse + specular) * material.color;
}
