// expect: pass
// a struct of its own for the unit vectors, select() in place of max, Korean comments
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 단위 벡터 두 개를 묶어 두는 구조체
struct UnitVecs {
    n: vec3<f32>,
    l: vec3<f32>,
}

fn make_vecs(frag: Fragment, lp: vec3<f32>) -> UnitVecs {
    var res: UnitVecs;
    res.n = normalize(frag.normal);          // 보간된 법선은 다시 정규화
    res.l = normalize(lp - frag.position);   // 표면 -> 조명
    return res;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let u = make_vecs(fragment, light.position);
    let cos_t = dot(u.n, u.l);
    // 음수면 0 (빛을 등진 면은 산란반사 없음)
    let lambert = select(0.0, cos_t, cos_t > 0.0);
    let total = material.ka * light.ambient + light.color * (material.kd * lambert);
    return total * material.color;
}
