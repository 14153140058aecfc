// The course's lighting formula on the GPU, term for term the twin of `src/lighting.rs`:
//
//     I     = Ka·Ia + (Ip / d) · ( Kd·max(N·L, 0) + Ks·max(V·R, 0)^n )
//     pixel = clamp(I ⊙ C, 0, 1)
//
// A directional light has L = −D everywhere and no 1/d; a spot multiplies the diffuse and
// specular terms by its cone factor (see `LightKind` in src/lighting.rs).
#define_import_path phong_lab::lighting

// Same values as TOUCHING_DISTANCE and MIN_ATTENUATION_DENOMINATOR in src/lighting.rs.
const TOUCHING_DISTANCE: f32 = 1e-6;
const MIN_ATTENUATION_DENOMINATOR: f32 = 1e-4;

// Mirrors `GpuPhongLight` in src/material/lights.rs.
struct PhongLight {
    // xyz: world position; w: 1.0 when the light is on, 0.0 when off.
    position: vec4<f32>,
    // rgb: the light's colour; w: its intensity (Ip = colour × intensity).
    color: vec4<f32>,
    // rgb: Ia, the ambient light colour (kept when the light is off).
    ambient: vec4<f32>,
    // xyz: kc, kl, kq of 1 / (kc + kl·d + kq·d²); every attenuation mode is one of these.
    attenuation: vec4<f32>,
    // xyz: D, unit length, in world space; w: the kind (0 point, 1 directional, 2 spot).
    direction: vec4<f32>,
    // x, y: a spot's cos inner, cos outer.
    cone: vec4<f32>,
}

const DIRECTIONAL_LIGHT: f32 = 1.0;
const SPOT_LIGHT: f32 = 2.0;

// How many slots the light loops run over: the pipeline's LIGHT_COUNT (PhongMaterial keeps it at
// the scene's light count), so that the loop has a constant trip count and unrolls; a slot past
// the buffer's `count` is skipped. Without the def, every slot.
#ifdef LIGHT_COUNT
const LOOP_LIGHTS: u32 = #{LIGHT_COUNT}u;
#else
const LOOP_LIGHTS: u32 = #{MAX_PHONG_LIGHTS}u;
#endif

struct PhongLights {
    count: u32,
    // x: the terms switched on (1 ambient, 2 diffuse, 4 specular); y: the specular model
    // (0 the lecture's (V·R)^n, 1 Blinn-Phong's (N·H)^n). Mirrors `LightingOptions`.
    options: vec4<u32>,
    lights: array<PhongLight, #{MAX_PHONG_LIGHTS}>,
}

// The one light buffer every material binds (`PHONG_LIGHTS_BUFFER`), at binding 1 of the
// material's group. The formula reads it where it lies: a storage struct passed to a function
// by value is copied per invocation, all MAX_PHONG_LIGHTS slots of it, for every pixel.
@group(#{MATERIAL_BIND_GROUP}) @binding(1) var<storage, read> phong_lights: PhongLights;

const AMBIENT_TERM: u32 = 1u;
const DIFFUSE_TERM: u32 = 2u;
const SPECULAR_TERM: u32 = 4u;
const BLINN_PHONG: u32 = 1u;

struct SurfaceCoefficients {
    color: vec3<f32>,
    ka: f32,
    kd: f32,
    ks: f32,
    shininess: f32,
}

// max(V·R, 0)^n with 0^0 = 1 and no NaN: pow(0, n) is undefined in WGSL. n is a uniform, so
// it picks by select, not by branch: lavapipe compiles a stage again at every bind while it
// branches on a uniform value (see `view_direction` in phong.wgsl).
fn specular_power(v_dot_r: f32, shininess: f32) -> f32 {
    let constant = shininess <= 0.0;
    if v_dot_r <= 0.0 {
        return select(0.0, 1.0, constant);
    }
    return select(pow(v_dot_r, shininess), 1.0, constant);
}

// A spot's clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1); a hard step when the
// two cones are one.
fn cone(cos_theta: f32, cos_inner: f32, cos_outer: f32) -> f32 {
    let width = cos_inner - cos_outer;
    if width <= 0.0 {
        return select(0.0, 1.0, cos_theta >= cos_outer);
    }
    return clamp((cos_theta - cos_outer) / width, 0.0, 1.0);
}

fn direction_or(v: vec3<f32>, fallback: vec3<f32>) -> vec3<f32> {
    let len = length(v);
    if len > 0.0 {
        return v / len;
    }
    return fallback;
}

// Light `index`'s contribution to I (before the object colour), with the switched-on terms.
fn light_intensity(
    surface: SurfaceCoefficients,
    index: u32,
    options: vec4<u32>,
    position: vec3<f32>,
    n: vec3<f32>,
    v: vec3<f32>,
) -> vec3<f32> {
    // One load of the light's four vectors (one bounds check), all of which the formula uses.
    let light = phong_lights.lights[index];
    let to_light = light.position.xyz - position;
    let distance = length(to_light);
    var l = n;
    if light.direction.w == DIRECTIONAL_LIGHT {
        l = -light.direction.xyz;
    } else if distance >= TOUCHING_DISTANCE {
        l = to_light / distance;
    }
    let n_dot_l = dot(n, l);
    let r = 2.0 * n_dot_l * n - l; // reflect(-L, N)
    var highlight = dot(v, r);
    if options.y == BLINN_PHONG {
        highlight = dot(n, direction_or(l + v, n));
    }
    var attenuation = 1.0;
    if light.direction.w != DIRECTIONAL_LIGHT {
        let k = light.attenuation.xyz;
        let denominator = k.x + k.y * distance + k.z * distance * distance;
        attenuation = 1.0 / max(denominator, MIN_ATTENUATION_DENOMINATOR);
    }
    var spot = 1.0;
    if light.direction.w == SPOT_LIGHT {
        spot = cone(dot(-l, light.direction.xyz), light.cone.x, light.cone.y);
    }
    let lit = light.color.rgb * light.color.w * light.position.w * attenuation * spot;
    var intensity = vec3(0.0);
    if (options.x & AMBIENT_TERM) != 0u {
        intensity += surface.ka * light.ambient.rgb;
    }
    if (options.x & DIFFUSE_TERM) != 0u {
        intensity += lit * surface.kd * max(n_dot_l, 0.0);
    }
    if (options.x & SPECULAR_TERM) != 0u {
        intensity += lit * surface.ks * specular_power(highlight, surface.shininess);
    }
    return intensity;
}

// I summed over every light of the light buffer, before the object colour. `normal` need not
// be unit length.
fn total_intensity(
    surface: SurfaceCoefficients,
    position: vec3<f32>,
    normal: vec3<f32>,
    view_direction: vec3<f32>,
) -> vec3<f32> {
    let n = direction_or(normal, vec3(0.0, 0.0, 1.0));
    let v = direction_or(view_direction, n);
    let options = phong_lights.options;
    let count = phong_lights.count;
    var intensity = vec3(0.0);
    for (var i = 0u; i < LOOP_LIGHTS; i += 1u) {
        if i >= count {
            break;
        }
        intensity += light_intensity(surface, i, options, position, n, v);
    }
    return intensity;
}

// clamp(I ⊙ C, 0, 1).
fn shade(
    surface: SurfaceCoefficients,
    position: vec3<f32>,
    normal: vec3<f32>,
    view_direction: vec3<f32>,
) -> vec3<f32> {
    let intensity = total_intensity(surface, position, normal, view_direction);
    return clamp(intensity * surface.color, vec3(0.0), vec3(1.0));
}

// What to write so that the target holds round(255 · value), with `alpha` for the blend: the
// person sees the formula's value, not its gamma twin. An sRGB target (a window's swapchain) encodes what it is given,
// so it gets the sRGB decoding of the value; a plain unorm target stores it as it is.
fn for_target(value: vec3<f32>, alpha: f32) -> vec4<f32> {
    let c = clamp(value, vec3(0.0), vec3(1.0));
#ifdef SRGB_TARGET
    let stored = select(pow((c + 0.055) / 1.055, vec3(2.4)), c / 12.92, c <= vec3(0.04045));
    return vec4(stored, alpha);
#else
    return vec4(c, alpha);
#endif
}
