// expect: fail L points from the light to the surface (light.position and fragment.position swapped)
// mistake on line 8: should be let lightDir = normalize(light.position - fragment.position);
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambient = material.ka * light.ambient;                     // 주변 조명 값
    let normalVector = normalize(fragment.normal);                 // 노말값을 정규화한다
    let lightDir = normalize(fragment.position - light.position);  // 표면과 조명의 위치로 조명의 방향 결정
    let diffuseLight = max(dot(normalVector, lightDir), 0.0);      // N·L, 음수 방지
    let diffuse = material.kd * diffuseLight * light.color;
    return (ambient + diffuse) * material.color;
}
