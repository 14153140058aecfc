// expect: fail view
// Isaac forgets to normalize the vertex-to-camera vector before V.R.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(p: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(p.normal);
    let Lraw = light.position - p.position;
    let d = length(Lraw);
    let L = normalize(Lraw);
    let V = p.view_position - p.position;
    let R = reflect(-L, N);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess) * light.color / d;
    return (ambient + diffuse + specular) * material.color;
}
