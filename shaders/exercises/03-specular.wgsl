// Exercise 3, specular: add Ks·max(V·R, 0)^n·Ip with R = reflect(−L, N) (no 1/d yet).
// `phong-lab exercise start 3` printed the lesson; `phong-lab check 03-specular.wgsl` grades this file.
// The inputs are in world space; Fragment.normal is interpolated and NOT normalized.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // Return the colour (the app clamps it to 0…1).
    return vec3(0.0);
}
