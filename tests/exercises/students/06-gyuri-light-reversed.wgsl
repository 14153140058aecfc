// expect: fail light
// Gyuri computes L as FragPos - lightPos, so it points from the light to the surface.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let tex_color = texel(fragment.uv);
    let base = tex_color * material.color;

    let nrm = normalize(fragment.normal);
    let lvec = fragment.position - light.position;
    let dist = length(lvec);
    let ldir = lvec / dist;
    let vdir = normalize(fragment.view_position - fragment.position);
    let rdir = reflect(-ldir, nrm);

    var i = material.ka * light.ambient;
    i += material.kd * max(dot(nrm, ldir), 0.0) * light.color / dist;
    i += material.ks * pow(max(dot(vdir, rdir), 0.0), material.shininess) * light.color / dist;
    return i * base;
}
