// expect: fail the object colour is added to the ambient term instead of multiplied
// mistake on line 8: should be return ambient * material.color;
#import phong_lab::exercise::{Fragment, Light, Material, texel}

// 주변 조명 (ambient): 빛의 색과 재질의 색의 합성
fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let ambient = material.ka * light.ambient;
    return ambient + material.color;
}
