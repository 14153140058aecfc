// expect: fail the view vector points from the camera to the surface instead of towards the camera
// mistake on line 12: should be let V = normalize(fragment.view_position - fragment.position);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // 법선, 조명 방향, 거리
    let N = normalize(fragment.normal);
    let lightVec = light.position - fragment.position;
    let d = length(lightVec);
    let L = lightVec / d;
    // 관찰자 방향
    let V = normalize(fragment.position - fragment.view_position);
    let R = reflect(-L, N);
    let amb = material.ka * light.ambient;
    let dif = material.kd * max(dot(N, L), 0.0);
    let spe = material.ks * pow(max(dot(V, R), 0.0), material.shininess);
    return (amb + light.color / d * (dif + spe)) * material.color;
}
