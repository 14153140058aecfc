// expect: fail the light intensity is clamped to 0…1 before it is multiplied by C, instead of clamping only the final colour
// mistake on line 15: should be let intensity = ambient + (diffuse + specular) * light.color / d;
#import phong_lab::exercise::{Fragment, Light, Material}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let n = normalize(vertex.normal);
    let to_light = light.position - vertex.position;
    let d = length(to_light);
    let l = to_light / d;
    let v = normalize(vertex.view_position - vertex.position);
    let r = reflect(-l, n);
    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(n, l), 0.0);
    let specular = material.ks * pow(max(dot(v, r), 0.0), material.shininess);
    let intensity = clamp(ambient + (diffuse + specular) * light.color / d, vec3<f32>(0.0), vec3<f32>(1.0));
    return intensity * material.color;
}
