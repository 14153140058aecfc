//! The formula inspector in the window: a click on a lit object shows N, L, V, R as arrows at
//! that point and a table of the formula's numbers next to the pixel the GPU drew there.

use bevy::{
    prelude::*,
    render::render_resource::TextureFormat,
    render::view::screenshot::{Screenshot, ScreenshotCaptured},
    window::PrimaryWindow,
};
use bevy_egui::{EguiContexts, egui, input::EguiWantsInput};

use crate::{
    lab::inspector::{InspectRay, InspectedPoint, Inspection, TexturePoint},
    lighting::{PhongTerms, SpecularModel},
    material::ShadingMode,
    text::Texts,
    text_id,
    texture::TextureFilter,
};

/// A left click on the scene (not on the overlay) inspects the point under the cursor.
pub(super) fn click_to_inspect(
    buttons: Res<ButtonInput<MouseButton>>,
    egui: Option<Res<EguiWantsInput>>,
    windows: Query<&Window, With<PrimaryWindow>>,
    cameras: Query<(&Camera, &GlobalTransform), With<Camera3d>>,
    mut requests: MessageWriter<InspectRay>,
    mut commands: Commands,
) {
    if !buttons.just_pressed(MouseButton::Left)
        || egui.is_some_and(|egui| egui.wants_any_pointer_input())
    {
        return;
    }
    let Ok(window) = windows.single() else {
        return;
    };
    let (Some(cursor), Some(physical)) =
        (window.cursor_position(), window.physical_cursor_position())
    else {
        return;
    };
    // The view under the cursor: while comparing, each third is a camera of its own.
    let Some((camera, transform)) = cameras
        .iter()
        .filter(|(camera, _)| {
            camera.is_active
                && camera
                    .logical_viewport_rect()
                    .is_some_and(|rect| rect.contains(cursor))
        })
        .max_by_key(|(camera, _)| camera.order)
    else {
        return;
    };
    let Ok(ray) = camera.viewport_to_world(transform, cursor) else {
        return;
    };
    let pixel = physical.as_uvec2();
    requests.write(InspectRay { ray, pixel });
    // What the GPU drew under the cursor: read from this frame's image of the window.
    commands.spawn(Screenshot::primary_window()).observe(
        move |captured: On<ScreenshotCaptured>, mut inspection: ResMut<Inspection>| {
            if let Some(point) = inspection.0.as_mut().filter(|p| p.pixel == pixel) {
                point.rendered = pixel_at(&captured.image, pixel);
            }
        },
    );
}

/// The displayed bytes of one pixel of a captured window image.
fn pixel_at(image: &Image, pixel: UVec2) -> Option<[u8; 3]> {
    let width = image.width();
    if pixel.x >= width || pixel.y >= image.height() {
        return None;
    }
    let data = image.data.as_ref()?;
    let i = ((pixel.y * width + pixel.x) * 4) as usize;
    let p = data.get(i..i + 4)?;
    Some(match image.texture_descriptor.format {
        TextureFormat::Bgra8Unorm | TextureFormat::Bgra8UnormSrgb => [p[2], p[1], p[0]],
        _ => [p[0], p[1], p[2]],
    })
}

/// N (white), L (yellow), V (cyan) and R (magenta) at the inspected point.
pub(super) fn draw_vectors(inspection: Res<Inspection>, mut gizmos: Gizmos) {
    let Some(point) = &inspection.0 else {
        return;
    };
    let Some(terms) = point.terms.first() else {
        return;
    };
    let p = point.position;
    for (vector, color) in [
        (terms.n, Color::WHITE),
        (terms.l, Color::srgb(1.0, 1.0, 0.0)),
        (terms.v, Color::srgb(0.0, 1.0, 1.0)),
        (terms.r, Color::srgb(1.0, 0.0, 1.0)),
    ] {
        gizmos.arrow(p, p + vector, color);
    }
}

pub(super) fn inspector_window(
    mut contexts: EguiContexts,
    inspection: Res<Inspection>,
    texts: Res<Texts>,
    help: Res<super::HelpOverlayEdge>,
    scale: Res<crate::material::RenderScale>,
) -> Result {
    let Some(point) = &inspection.0 else {
        return Ok(());
    };
    let Some(t) = point.terms.first() else {
        return Ok(());
    };
    let ctx = contexts.ctx_mut()?;
    let vec = |v: Vec3| format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z);
    egui::Window::new(texts.get(text_id!("inspector.title")))
        .anchor(egui::Align2::LEFT_BOTTOM, [help.0 + 8.0, -8.0])
        .resizable(false)
        .show(ctx, |ui| {
            ui.label(texts.fill(
                text_id!("inspector.point"),
                &[&vec(point.position), &point.pixel.x, &point.pixel.y],
            ));
            ui.label(texts.get(text_id!("inspector.legend")));
            egui::Grid::new("inspector")
                .striped(true)
                .show(ui, |ui| formula_rows(ui, point, t, &texts));
            if point.shading != ShadingMode::Phong {
                let mode = texts.get(point.shading.label());
                ui.label(texts.fill(text_id!("inspector.not_phong"), &[&mode]));
            }
            if scale.is_scaled() {
                ui.label(texts.fill(text_id!("inspector.scaled"), &[&scale.0]));
            }
        });
    Ok(())
}

/// What the texture gave: the UV, the filter (and the level of detail for `mipmap`), each
/// texel read with its weight, and the resulting `C`.
fn texture_rows(row: &mut impl FnMut(&str, String), texture: &TexturePoint, texts: &Texts) {
    let vec = |v: Vec3| format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z);
    row(
        "u, v",
        format!("({:.4}, {:.4})", texture.uv.x, texture.uv.y),
    );
    row(
        texts.get(text_id!("status.filter")),
        texts.get(texture.filter.label()).into(),
    );
    if texture.filter == TextureFilter::Mipmap {
        row(
            texts.get(text_id!("inspector.mip_level")),
            format!("{:.2}", texture.lod),
        );
    }
    for (level, [x, y], bytes, weight) in &texture.read.texels {
        row(
            &texts.fill(text_id!("inspector.texel"), &[&x, &y, &level]),
            format!("{bytes:?} × {weight:.3}"),
        );
    }
    row(
        texts.get(text_id!("inspector.texture_color")),
        vec(texture.read.value.truncate() * texture.material_color),
    );
}

/// The table: the vectors, the dot products, the distance, each term, the formula's value,
/// what the shading mode computes, and the GPU's pixel beside it.
fn formula_rows(ui: &mut egui::Ui, point: &InspectedPoint, t: &PhongTerms, texts: &Texts) {
    let vec = |v: Vec3| format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z);
    let mut row = |label: &str, value: String| {
        ui.label(label);
        ui.monospace(value);
        ui.end_row();
    };
    row("N", vec(t.n));
    // A directional light's L is −D everywhere: it has no position to point at.
    match t.distance {
        Some(_) => row("L", vec(t.l)),
        None => row("L = −D", vec(t.l)),
    }
    row("V", vec(t.v));
    row("R", vec(t.r));
    row("N·L", format!("{:.4}", t.n_dot_l));
    match point.options.specular_model {
        SpecularModel::Phong => row("V·R", format!("{:.4}", t.v_dot_r)),
        SpecularModel::BlinnPhong => row("N·H", format!("{:.4}", t.n_dot_h)),
    }
    match t.distance {
        Some(d) => {
            row("d", format!("{d:.4}"));
            row(
                texts.get(text_id!("panel.attenuation")),
                format!("{:.4}", t.attenuation),
            );
        }
        None => row(
            texts.get(text_id!("panel.attenuation")),
            texts.get(text_id!("inspector.no_distance")).into(),
        ),
    }
    if let Some(cone) = t.cone {
        row(texts.get(text_id!("inspector.cone")), format!("{cone:.4}"));
    }
    row("Ka·Ia", vec(t.ambient));
    // The factors on Ip as this light has them: no `att` without a distance, a cone for a spot.
    let factors = match (t.distance, t.cone) {
        (None, _) => "Ip",
        (Some(_), None) => "Ip·att",
        (Some(_), Some(_)) => "Ip·att·cone",
    };
    row(&format!("{factors}·Kd·(N·L)"), vec(t.diffuse));
    row(&format!("{factors}·Ks·(…)^n"), vec(t.specular));
    if let Some(texture) = &point.texture {
        texture_rows(&mut row, texture, texts);
    }
    row("I", vec(point.intensity()));
    row("clamp(I × C)", vec(point.formula));
    let f = point.formula_8bit();
    row(
        texts.get(text_id!("inspector.formula_8bit")),
        format!("{f:?}"),
    );
    let mode = texts.get(point.shading.label());
    if point.shading != ShadingMode::Phong {
        row(
            &texts.fill(text_id!("inspector.mode_value"), &[&mode]),
            format!("{} {:?}", vec(point.shaded), point.shaded_8bit()),
        );
        row(
            &texts.fill(text_id!("inspector.mode_loss"), &[&mode]),
            format!("{:?}", point.mode_loss()),
        );
    }
    let gpu_pixel = texts.get(text_id!("inspector.gpu_pixel"));
    match (point.rendered, point.difference()) {
        (Some(r), Some(d)) => {
            row(gpu_pixel, format!("{r:?}"));
            row(
                &texts.fill(text_id!("inspector.difference"), &[&mode]),
                format!("{d:?}"),
            );
        }
        _ => row(gpu_pixel, texts.get(text_id!("inspector.reading")).into()),
    }
}
