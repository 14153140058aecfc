// expect: pass
// its own struct for N and L, inverseSqrt instead of normalize, select instead of max, C multiplied first
#import phong_lab::exercise::{Fragment, Light, Material, texel}

struct Dirs {
    n: vec3<f32>,
    l: vec3<f32>,
}

fn unit(v: vec3<f32>) -> vec3<f32> {
    return v * inverseSqrt(dot(v, v));
}

fn make_dirs(fragment: Fragment, light: Light) -> Dirs {
    return Dirs(unit(fragment.normal), unit(light.position - fragment.position));
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let dirs = make_dirs(fragment, light);
    let cos_t = dot(dirs.n, dirs.l);
    // 빛이 뒤에서 오면 산란반사는 0
    let lambert = select(0.0, cos_t, cos_t > 0.0);
    let i = material.ka * light.ambient + light.color * (material.kd * lambert);
    return material.color * i;
}
