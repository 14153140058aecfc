// expect: pass
// Nora keeps her exercise 4 lighting in a helper returning I, and multiplies by the texel and the colour in shade().
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn intensity(f: Fragment, lt: Light, m: Material) -> vec3<f32> {
    let N = normalize(f.normal);
    let D = lt.position - f.position;
    let inv_d = inverseSqrt(dot(D, D));
    let L = D * inv_d;
    let V = normalize(f.view_position - f.position);
    let R = reflect(-L, N);
    let NdotL = dot(N, L);
    let VdotR = dot(V, R);
    let diffuse = m.kd * select(0.0, NdotL, NdotL > 0.0);
    let specular = m.ks * pow(max(VdotR, 0.0), m.shininess);
    return m.ka * lt.ambient + lt.color * inv_d * (diffuse + specular);
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let tex = texel(fragment.uv);
    let pixel = intensity(fragment, light, material) * tex * material.color;
    return clamp(pixel, vec3(0.0), vec3(1.0));
}
