// expect: fail the texel is gamma-decoded with pow(·, 2.2) although the texture is already the formula's linear C
// mistake on line 7: should be let albedo = texel(fragment.uv) * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // sRGB -> linear
    let albedo = pow(texel(fragment.uv), vec3<f32>(2.2)) * material.color;
    let N = normalize(fragment.normal);
    let toL = light.position - fragment.position;
    let d = length(toL);
    let L = toL / d;
    let V = normalize(fragment.view_position - fragment.position);
    let R = reflect(-L, N);
    let I = material.ka * light.ambient + light.color / d * (material.kd * max(dot(N, L), 0.0) + material.ks * pow(max(dot(V, R), 0.0), material.shininess));
    return I * albedo;
}
