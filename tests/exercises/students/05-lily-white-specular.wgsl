// expect: fail color
// Lily wants white highlights, so she multiplies C into ambient and diffuse but adds the specular term uncoloured.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let N = normalize(vertex.normal);
    let toLight = light.position - vertex.position;
    let d = length(toLight);
    let L = toLight / d;
    let V = normalize(vertex.view_position - vertex.position);
    let R = reflect(-L, N);

    let ambient = material.ka * light.ambient;
    let diffuse = material.kd * max(dot(N, L), 0.0) * light.color / d;
    let specular = material.ks * pow(max(dot(V, R), 0.0), material.shininess) * light.color / d;
    return (ambient + diffuse) * material.color + specular;
}
