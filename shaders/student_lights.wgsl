// A student's formula summed over the scene's lights (`--formula FILE`, labs.md §12): each light
// of a kind the student's exercise covers gets the student's function, every other light the
// course's own term (`light_intensity` ⊙ C), and `phong.wgsl` (compiled with STUDENT_FORMULA)
// clamps the sum once, as the course's formula clamps its sum. The app writes the import of the
// student's module in place of STUDENT_IMPORT and the function's path in place of
// STUDENT_FUNCTION. COVERS_POINT, COVERS_SPOT: the kinds the exercise covers. STUDENT_READS_TEXEL
// (exercise 6): C is the material's colour and the student multiplies `texel(uv)` in;
// otherwise C already holds the texel.
#define_import_path phong_lab::student_lights

#import bevy_pbr::mesh_view_bindings::view
#import phong_lab::lighting::{
    SurfaceCoefficients, LOOP_LIGHTS, phong_lights, light_intensity, direction_or
}
#import phong_lab::lighting
#import phong_lab::exercise::{Fragment, Light, Material, texel}
STUDENT_IMPORT

// Whether the student's exercise covers a light of this kind (`direction.w`, see PhongLight).
fn covers(kind: f32) -> bool {
#ifdef COVERS_POINT
    if kind == 0.0 {
        return true;
    }
#endif
#ifdef COVERS_SPOT
    if kind == lighting::SPOT_LIGHT {
        return true;
    }
#endif
    return false;
}

// Σ over the lights of I ⊙ C at `position`, not clamped. `normal` as the contract gives it (not
// normalized); `view_direction` is the course's V, for the lights the course's formula lights.
fn sum(
    surface: SurfaceCoefficients,
    position: vec3<f32>,
    normal: vec3<f32>,
    view_direction: vec3<f32>,
    uv: vec2<f32>,
) -> vec3<f32> {
    let at = Fragment(position, normal, view.world_position, uv);
    let material = Material(surface.color, surface.ka, surface.kd, surface.ks, surface.shininess);
    let n = direction_or(normal, vec3(0.0, 0.0, 1.0));
    let v = direction_or(view_direction, n);
    let options = phong_lights.options;
    // The course's lights take C with the texel in, as the course's formula does.
#ifdef STUDENT_READS_TEXEL
    let course_color = texel(uv) * surface.color;
#else
    let course_color = surface.color;
#endif
    let count = phong_lights.count;
    var total = vec3(0.0);
    for (var i = 0u; i < LOOP_LIGHTS; i += 1u) {
        if i >= count {
            break;
        }
        let light = phong_lights.lights[i];
        if covers(light.direction.w) {
            let ip = light.color.rgb * light.color.w * light.position.w;
            let contract = Light(
                light.position.xyz, ip, light.ambient.rgb, light.direction.xyz, light.cone.x, light.cone.y
            );
            total += STUDENT_FUNCTION(at, contract, material);
        } else {
            total += light_intensity(surface, i, options, position, n, v) * course_color;
        }
    }
    return total;
}
