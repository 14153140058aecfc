// expect: pass
// Helper function for the ambient term, final colour saturated to 0..1 by hand.
#import phong_lab::exercise::{Fragment, Light, Material, texel}

fn ambient_term(ka: f32, ia: vec3<f32>) -> vec3<f32> {
    return ka * ia;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    return saturate(ambient_term(material.ka, light.ambient) * material.color);
}
