// expect: pass
// d from sqrt(dot(x, x)), 1/d kept as a factor and multiplied, specular summed before diffuse, ambient added last
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let toLight = light.position - fragment.position;
    let dist = sqrt(dot(toLight, toLight));
    let invDist = 1.0 / dist;
    let lightDir = toLight * invDist;
    let normal = normalize(fragment.normal);
    let viewDir = normalize(fragment.view_position - fragment.position);
    let reflected = reflect(-lightDir, normal);
    let spec = material.ks * pow(max(dot(reflected, viewDir), 0.0), material.shininess);
    let diff = material.kd * max(dot(lightDir, normal), 0.0);
    // Ip/d 는 산란과 거울반사에만 곱한다
    let direct = light.color * invDist * (spec + diff);
    return (direct + material.ka * light.ambient) * material.color;
}
