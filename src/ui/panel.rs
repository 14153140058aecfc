//! The control panel (F2): every symbol of the formula, live. It only reads the world and
//! sends [`Edit`]s; the lab applies them on the next frame, as it does for tests.

use bevy::{
    diagnostic::{DiagnosticsStore, FrameTimeDiagnosticsPlugin},
    prelude::*,
};
use bevy_egui::{EguiContexts, egui};

use crate::{
    lab::{
        edits::{Edit, EditTarget, LightField, MaterialField},
        inspector::Inspection,
    },
    lighting::{Attenuation, LightingOptions, SpecularModel},
    material::{LightingSettings, PhongLight, PhongMaterial, ShadingMode, warmup::PipelineWarmup},
};

/// Whether the panel is open, and whether edits go to the selected object or to all.
#[derive(Resource, Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PanelState {
    pub open: bool,
    pub selected_only: bool,
}

#[allow(clippy::too_many_arguments, clippy::type_complexity)]
pub(super) fn control_panel(
    mut contexts: EguiContexts,
    mut panel: ResMut<PanelState>,
    inspection: Res<Inspection>,
    objects: Query<
        (Entity, Option<&Name>, &MeshMaterial3d<PhongMaterial>),
        Without<PipelineWarmup>,
    >,
    materials: Res<Assets<PhongMaterial>>,
    lights: Query<&PhongLight>,
    settings: Res<LightingSettings>,
    screenshot: Res<super::screenshot::LastScreenshot>,
    diagnostics: Res<DiagnosticsStore>,
    mut edits: MessageWriter<Edit>,
) -> Result {
    if !panel.open {
        return Ok(());
    }
    let selected = inspection.0.as_ref().map(|point| point.entity);
    let target = match (panel.selected_only, selected) {
        (true, Some(entity)) => EditTarget::Object(entity),
        _ => EditTarget::All,
    };
    let shown = match target {
        EditTarget::Object(entity) => objects.get(entity).ok(),
        EditTarget::All => objects.iter().next(),
    };
    let Some(material) = shown.and_then(|(_, _, handle)| materials.get(handle)) else {
        return Ok(());
    };
    let Some(light) = lights.iter().next() else {
        return Ok(());
    };
    let ctx = contexts.ctx_mut()?;
    egui::Window::new("Lighting lab (F2)")
        .anchor(egui::Align2::RIGHT_TOP, [-8.0, 8.0])
        .resizable(false)
        .show(ctx, |ui| {
            ui.heading("Material");
            ui.horizontal(|ui| {
                ui.radio_value(&mut panel.selected_only, false, "all objects");
                let name = selected
                    .and_then(|e| objects.get(e).ok())
                    .and_then(|(_, name, _)| name.map(|n| n.to_string()))
                    .unwrap_or_else(|| "click an object".into());
                ui.add_enabled_ui(selected.is_some(), |ui| {
                    ui.radio_value(&mut panel.selected_only, true, format!("selected: {name}"));
                });
            });
            let mut send = |field| {
                edits.write(Edit::Material(target, field));
            };
            let mut color = material.color.truncate().to_array();
            if ui.color_edit_button_rgb(&mut color).changed() {
                send(MaterialField::Color(Vec3::from_array(color)));
            }
            let mut value = material.ka;
            if ui
                .add(egui::Slider::new(&mut value, 0.0..=1.0).text("Ka"))
                .changed()
            {
                send(MaterialField::Ka(value));
            }
            let mut value = material.kd;
            if ui
                .add(egui::Slider::new(&mut value, 0.0..=2.0).text("Kd"))
                .changed()
            {
                send(MaterialField::Kd(value));
            }
            let mut value = material.ks;
            if ui
                .add(egui::Slider::new(&mut value, 0.0..=2.0).text("Ks"))
                .changed()
            {
                send(MaterialField::Ks(value));
            }
            let mut value = material.shininess.max(1.0);
            let slider = egui::Slider::new(&mut value, 1.0..=1024.0)
                .logarithmic(true)
                .text("shininess n");
            if ui.add(slider).changed() {
                send(MaterialField::Shininess(value));
            }

            ui.separator();
            ui.heading("Light");
            let mut light_edit = |field| {
                edits.write(Edit::Light(field));
            };
            let mut on = light.on;
            if ui.checkbox(&mut on, "on (off: ambient only)").changed() {
                light_edit(LightField::On(on));
            }
            let mut color = light.color.to_array();
            if ui.color_edit_button_rgb(&mut color).changed() {
                light_edit(LightField::Color(Vec3::from_array(color)));
            }
            let mut intensity = light.intensity;
            if ui
                .add(egui::Slider::new(&mut intensity, 0.0..=20.0).text("intensity"))
                .changed()
            {
                light_edit(LightField::Intensity(intensity));
            }
            let mut attenuation = light.attenuation;
            ui.horizontal(|ui| {
                ui.label("attenuation");
                ui.radio_value(&mut attenuation, Attenuation::None, "none");
                ui.radio_value(&mut attenuation, Attenuation::InverseDistance, "1/d");
                if ui
                    .radio(
                        matches!(attenuation, Attenuation::Quadratic { .. }),
                        "quadratic",
                    )
                    .clicked()
                    && !matches!(attenuation, Attenuation::Quadratic { .. })
                {
                    attenuation = Attenuation::DEFAULT_QUADRATIC;
                }
            });
            if let Attenuation::Quadratic {
                constant,
                linear,
                quadratic,
            } = &mut attenuation
            {
                ui.horizontal(|ui| {
                    ui.add(
                        egui::DragValue::new(constant)
                            .speed(0.01)
                            .range(0.0..=10.0)
                            .prefix("kc "),
                    );
                    ui.add(
                        egui::DragValue::new(linear)
                            .speed(0.01)
                            .range(0.0..=10.0)
                            .prefix("kl "),
                    );
                    ui.add(
                        egui::DragValue::new(quadratic)
                            .speed(0.001)
                            .range(0.0..=10.0)
                            .prefix("kq "),
                    );
                });
            }
            if attenuation != light.attenuation && attenuation.coefficients() != Vec3::ZERO {
                light_edit(LightField::Attenuation(attenuation));
            }

            ui.separator();
            ui.heading("Formula");
            let mut mode = settings.shading;
            ui.horizontal(|ui| {
                ui.label("shading");
                for m in ShadingMode::ALL {
                    ui.radio_value(&mut mode, m, m.name());
                }
            });
            if mode != settings.shading {
                edits.write(Edit::Shading(mode));
            }
            let mut options: LightingOptions = settings.options;
            ui.horizontal(|ui| {
                ui.checkbox(&mut options.ambient, "ambient");
                ui.checkbox(&mut options.diffuse, "diffuse");
                ui.checkbox(&mut options.specular, "specular");
            });
            ui.horizontal(|ui| {
                ui.label("specular");
                ui.radio_value(
                    &mut options.specular_model,
                    SpecularModel::Phong,
                    "Phong (V·R)",
                );
                ui.radio_value(
                    &mut options.specular_model,
                    SpecularModel::BlinnPhong,
                    "Blinn-Phong (N·H)",
                );
            });
            if options != settings.options {
                edits.write(Edit::Options(options));
            }
            ui.monospace(formula_text(material, light, &settings.options));
            if ui.button("Reset").clicked() {
                edits.write(Edit::Reset);
            }
            if let Some(path) = &screenshot.0 {
                ui.separator();
                ui.label(format!("Screenshot (F12): {}", path.display()));
            }
            ui.separator();
            ui.monospace(frame_time_text(&diagnostics));
        });
    Ok(())
}

/// Bevy's frame-time diagnostics, smoothed: "frame 16.7 ms (60 fps)". The window draws only
/// when something changes, so while it is idle this is the time between the last frames drawn.
fn frame_time_text(diagnostics: &DiagnosticsStore) -> String {
    let value = |path| {
        diagnostics
            .get(path)
            .and_then(|diagnostic| diagnostic.smoothed())
    };
    match (
        value(&FrameTimeDiagnosticsPlugin::FRAME_TIME),
        value(&FrameTimeDiagnosticsPlugin::FPS),
    ) {
        (Some(ms), Some(fps)) => format!("frame {ms:.1} ms ({fps:.0} fps)"),
        _ => "frame time: measuring…".to_string(),
    }
}

/// The formula written out with the current numbers.
pub fn formula_text(
    material: &PhongMaterial,
    light: &PhongLight,
    options: &LightingOptions,
) -> String {
    let ip = light.radiance();
    let ia = light.ambient_color();
    let attenuation = match light.attenuation {
        Attenuation::None => "1".to_string(),
        Attenuation::InverseDistance => "1/d".to_string(),
        Attenuation::Quadratic {
            constant,
            linear,
            quadratic,
        } => format!("1/({constant:.2} + {linear:.2}·d + {quadratic:.3}·d²)"),
    };
    let highlight = match options.specular_model {
        SpecularModel::Phong => "V·R",
        SpecularModel::BlinnPhong => "N·H",
    };
    let term = |on: bool, text: String| if on { text } else { format!("[{text}: off]") };
    let c = material.color;
    format!(
        "I = {}\n  + ({:.2}, {:.2}, {:.2})·{attenuation}·({} + {})\npixel = clamp(I × ({:.2}, {:.2}, {:.2}))",
        term(
            options.ambient,
            format!("{:.2}·({:.2}, {:.2}, {:.2})", material.ka, ia.x, ia.y, ia.z)
        ),
        ip.x,
        ip.y,
        ip.z,
        term(options.diffuse, format!("{:.2}·max(N·L,0)", material.kd)),
        term(
            options.specular,
            format!(
                "{:.2}·max({highlight},0)^{:.0}",
                material.ks, material.shininess
            )
        ),
        c.x,
        c.y,
        c.z,
    )
}
