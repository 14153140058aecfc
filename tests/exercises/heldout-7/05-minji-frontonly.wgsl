// expect: fail the specular term is switched off wherever N·L ≤ 0, which the formula does not do
// mistake on line 14: should be let spec = pow(max(dot(v, r), 0.0), material.shininess);
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let to_light = light.position - vertex.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let ndotl = dot(n, l);
    // 빛을 받는 면에서만 하이라이트가 생기도록
    let spec = select(0.0, pow(max(dot(v, r), 0.0), material.shininess), ndotl > 0.0);
    let diffuse = material.kd * max(ndotl, 0.0);
    let specular = material.ks * spec;
    return (material.ka * light.ambient + light.color / d * (diffuse + specular)) * material.color;
}
