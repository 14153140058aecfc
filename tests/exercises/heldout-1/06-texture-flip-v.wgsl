// expect: fail texture
// OpenGL habit: flipped the texture vertically, texel(vec2(u, 1 - v)).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    let d = length(toLight);
    let N = normalize(fragment.normal);
    let L = normalize(toLight);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let I = material.ka * light.ambient
          + light.color / d * (material.kd * max(dot(N, L), 0.0) + material.ks * pow(max(dot(V, R), 0.0), material.shininess));
    let uv = vec2<f32>(fragment.uv.x, 1.0 - fragment.uv.y);
    return I * texel(uv) * material.color;
}
