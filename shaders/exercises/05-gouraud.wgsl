// Exercise 5, Gouraud: exercise 4's formula per vertex; the app interpolates the colours.
// `phong-lab exercise start 5` printed the lesson; `phong-lab check 05-gouraud.wgsl` grades this file.
// The inputs are in world space; Fragment.normal is interpolated and NOT normalized.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    // Return the colour (the app clamps it to 0…1).
    return vec3(0.0);
}
