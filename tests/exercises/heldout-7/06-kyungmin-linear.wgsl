// expect: fail the texel is gamma-decoded with pow(·, 2.2) although the course uses its bytes as they are
// mistake on line 7: should be let albedo = texel(fragment.uv);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 텍스처는 sRGB라서 선형 공간으로 바꿔야 한다
    let albedo = pow(texel(fragment.uv), vec3<f32>(2.2));
    let c = albedo * material.color;
    let n = normalize(fragment.normal);
    let to_light = light.position - fragment.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(fragment.view_position - fragment.position);
    let r = reflect(-l, n);
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    let intensity = material.ka * light.ambient + light.color / d * (diffuse + specular);
    return intensity * c;
}
