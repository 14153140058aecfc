// Exercise 7, spot: exercise 4 for a spotlight, its diffuse and specular terms times the cone factor.
// `phong-lab exercise start 7` printed the lesson; `phong-lab check 07-spot.wgsl` grades this file.
// The inputs are in world space; Fragment.normal is interpolated and NOT normalized.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    // Return the colour (the app clamps it to 0…1).
    return vec3(0.0);
}
