// expect: fail the texture's v coordinate is flipped (1 − v) as the OpenGL programs needed, so the image comes out upside down
// mistake on line 16: should be let tex = texel(fragment.uv);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(fragment.normal);
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let l = toLight / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess) * light.color / d;
    // OpenGL 에서는 이미지가 뒤집혀서 v 를 뒤집었음
    let tex = texel(vec2<f32>(fragment.uv.x, 1.0 - fragment.uv.y));
    return (ambient + diffuse + specular) * tex * material.color;
}
