// expect: fail d is taken as the length of the already normalized L, so d is always 1 and there is no falloff
// mistake on line 9: should be let d = length(light.position - fragment.position);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let l = normalize(light.position - fragment.position);
    // 광원까지의 거리
    let d = length(l);
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color / d;
    return (ambient + diffuse + specular) * material.color;
}
