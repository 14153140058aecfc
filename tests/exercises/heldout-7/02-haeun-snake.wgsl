// expect: fail the object colour multiplies only the diffuse term, the ambient term is left uncoloured
// mistake on line 11: should be return (ambient + diffuse) * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let normal = normalize(fragment.normal);
    let light_dir = normalize(light.position - fragment.position);
    let diffuse_strength = max(dot(normal, light_dir), 0.0);
    let ambient = material.ka * light.ambient;
    let diffuse = light.color * material.kd * diffuse_strength;
    return ambient + diffuse * material.color;
}
