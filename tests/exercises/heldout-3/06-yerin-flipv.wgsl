// expect: fail texture coordinate v flipped (1 - uv.y), as for an OpenGL image
// mistake on line 7: should be let tex = texel(fragment.uv);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // flip v like in OpenGL
    let tex = texel(vec2(fragment.uv.x, 1.0 - fragment.uv.y));
    let C = tex * material.color;
    let N = normalize(fragment.normal);
    let L = normalize(light.position - fragment.position);
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let d = length(light.position - fragment.position);
    let diff = max(dot(N, L), 0.0);
    let spec = pow(max(dot(V, R), 0.0), material.shininess);
    let I = material.ka * light.ambient + light.color / d * (material.kd * diff + material.ks * spec);
    return I * C;
}
