// expect: pass
// its own struct for the geometry, inverseSqrt for both L and 1/d, select() instead of max
#import phong_lab::exercise::{Fragment, Light, Material, texel}

struct Geometry {
    n: vec3<f32>,
    l: vec3<f32>,
    v: vec3<f32>,
    inv_d: f32,
}

fn geometry_of(f: Fragment, light_pos: vec3<f32>) -> Geometry {
    let to_light = light_pos - f.position;
    let inv_d = inverseSqrt(dot(to_light, to_light));
    var g: Geometry;
    g.n = normalize(f.normal);
    g.l = to_light * inv_d;
    g.v = normalize(f.view_position - f.position);
    g.inv_d = inv_d;
    return g;
}

fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {
    let g = geometry_of(fragment, light.position);
    let ndotl = dot(g.n, g.l);
    let diffuse = material.kd * select(0.0, ndotl, ndotl > 0.0);
    // R = reflect(-L, N)
    let vdotr = dot(g.v, reflect(-g.l, g.n));
    let specular = material.ks * pow(select(0.0, vdotr, vdotr > 0.0), material.shininess);
    let ambient = material.ka * light.ambient;
    return (ambient + (diffuse + specular) * g.inv_d * light.color) * material.color;
}
