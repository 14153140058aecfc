// expect: pass
// One-liner, factors in a different order, imports only what it uses.
#import phong_lab::exercise::{Fragment, Light, Material}

fn shade(frag: Fragment, lt: Light, mat: Material) -> vec3<f32> {
    return mat.color * lt.ambient * mat.ka;
}
