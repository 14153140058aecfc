// expect: fail abs(N·L) lights the back side as brightly as the front instead of max(N·L, 0)
// mistake on line 13: should be let diffuse = material.kd * max(dot(n, l), 0.0);
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let to_light = light.position - vertex.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    // 양면 조명
    let diffuse = material.kd * abs(dot(n, l));
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    return (material.ka * light.ambient + light.color / d * (diffuse + specular)) * material.color;
}
