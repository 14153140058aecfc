// expect: fail light
// Normalized N but forgot to normalize the light vector (lightPos - FragPos).
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let norm = normalize(fragment.normal);
    let lightDir = light.position - fragment.position;
    let diffuseLight = max(dot(norm, lightDir), 0.0);
    let diffuse = material.kd * diffuseLight * light.color;
    return (material.ka * light.ambient + diffuse) * material.color;
}
