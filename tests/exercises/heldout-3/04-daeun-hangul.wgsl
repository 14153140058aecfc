// expect: pass
// Exercise 4: Hangul identifiers, dividing by d once at the end.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let 법선 = normalize(fragment.normal);
    let 광선 = light.position - fragment.position;
    let 거리 = length(광선);
    let 빛방향 = 광선 / 거리;
    let 시선 = normalize(fragment.view_position - fragment.position);
    let 반사 = reflect(-빛방향, 법선);
    let 난반사 = material.kd * max(dot(법선, 빛방향), 0.0);
    let 정반사 = material.ks * pow(max(dot(시선, 반사), 0.0), material.shininess);
    // 환경광은 거리와 무관하고, 나머지는 마지막에 한 번만 나눈다
    let 직접광 = light.color * (난반사 + 정반사);
    return (material.ka * light.ambient + 직접광 / 거리) * material.color;
}
