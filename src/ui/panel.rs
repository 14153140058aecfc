//! The control panel (F2): every symbol of the formula, live. It only reads the world and
//! sends [`Edit`]s; the lab applies them on the next frame, as it does for tests. The render
//! scale, a setting of the window rather than of the lab, it sets itself.

use std::ops::RangeInclusive;

use bevy::{
    diagnostic::{DiagnosticsStore, FrameTimeDiagnosticsPlugin},
    prelude::*,
};
use bevy_egui::{EguiContexts, egui};

use crate::{
    lab::{
        edits::{Edit, EditTarget, LightField, LightTarget, MaterialField},
        inspector::Inspection,
        textures::{TextureLibrary, TextureSource},
    },
    lighting::{
        Attenuation, AttenuationMode, DEFAULT_SPOT_DEG, LightKind, LightKindName, LightingOptions,
        SpecularModel, limits,
    },
    material::{
        AutoRenderScale, LightingSettings, PhongLight, PhongMaterial, RenderScale, SceneObject,
        ShadingMode,
    },
    scenes::kit::light::{LightRig, main_light_first},
    text::Texts,
    text_id,
    texture::TextureFilter,
};

/// Whether the panel is open, whether edits go to the selected object or to all, and which
/// light it edits (the first when none was chosen).
#[derive(Resource, Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PanelState {
    pub open: bool,
    pub selected_only: bool,
    pub light: Option<Entity>,
}

type PanelObjects<'w, 's> = Query<
    'w,
    's,
    (
        Entity,
        Option<&'static Name>,
        &'static MeshMaterial3d<PhongMaterial>,
    ),
    SceneObject,
>;

// The panel shows most of the app's state: one system reads it all, so one frame's panel is
// consistent.
#[allow(clippy::too_many_arguments)]
pub(super) fn control_panel(
    mut contexts: EguiContexts,
    mut panel: ResMut<PanelState>,
    inspection: Res<Inspection>,
    objects: PanelObjects,
    materials: Res<Assets<PhongMaterial>>,
    lights: Query<(Entity, &PhongLight, Option<&Name>, Has<LightRig>)>,
    (settings, area): (Res<LightingSettings>, Res<crate::lab::compare::CompareArea>),
    screenshot: Res<super::screenshot::LastScreenshot>,
    (diagnostics, mut scale, mut auto): (
        Res<DiagnosticsStore>,
        ResMut<RenderScale>,
        Option<ResMut<AutoRenderScale>>,
    ),
    (images, library): (Res<Assets<Image>>, Res<TextureLibrary>),
    texts: Res<Texts>,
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
    // The main light first, then the others in the order they were made.
    let mut lights: Vec<_> = lights.iter().collect();
    lights.sort_by_key(|(entity, ..)| *entity);
    let lights = main_light_first(
        lights
            .into_iter()
            .map(|(entity, light, name, keyed)| ((entity, light, name), keyed)),
    );
    let Some(&(light_entity, light, _)) = panel
        .light
        .and_then(|chosen| lights.iter().find(|(entity, ..)| *entity == chosen))
        .or(lights.first())
    else {
        return Ok(());
    };
    let ctx = contexts.ctx_mut()?;
    let texts = &*texts;
    let mut picked_scale = None;
    let window = egui::Window::new(texts.get(text_id!("panel.title")));
    let compare = settings.compare.then_some(&*area);
    let height = super::band_below_views(ctx, &area)
        .filter(|_| settings.compare)
        .unwrap_or(ctx.content_rect().height());
    super::place_overlay(window, ctx, egui::Align2::RIGHT_TOP, compare)
        .resizable(false)
        // Taller than a small window with the curves open: it scrolls, and takes the height.
        .vscroll(true)
        .min_height(height - 48.0)
        .show(ctx, |ui| {
            ui.heading(texts.get(text_id!("panel.material")));
            target_choice(ui, &mut panel, selected, &objects, texts);
            material_section(ui, material, target, texts, &mut edits);
            let shows = material
                .texture
                .as_ref()
                .and_then(|image| library.describe(image, &images));
            texture_section(ui, shows, target, texts, &mut edits);
            ui.separator();
            ui.heading(texts.get(text_id!("panel.light")));
            light_choice(ui, &mut panel, light_entity, &lights, texts);
            light_section(ui, LightTarget::One(light_entity), light, texts, &mut edits);
            ui.separator();
            ui.heading(texts.get(text_id!("panel.formula")));
            formula_section(ui, material, light, &settings, texts, &mut edits);
            egui::CollapsingHeader::new(texts.get(text_id!("curves.title")))
                .default_open(true)
                .show(ui, |ui| {
                    super::curves::curves_section(
                        ui,
                        material.shininess,
                        settings.options.specular_model,
                        light.attenuation,
                        inspection.0.as_ref(),
                        texts,
                    );
                });
            if let Some(path) = &screenshot.0 {
                ui.separator();
                ui.label(texts.fill(text_id!("panel.screenshot"), &[&path.display()]));
            }
            ui.separator();
            picked_scale = render_scale_choice(ui, *scale, auto.as_deref(), texts);
            ui.monospace(frame_time_text(&diagnostics, texts));
        });
    // Written only when picked: a frame of the open panel changes nothing.
    if let Some(picked) = picked_scale {
        if let Some(auto) = auto.as_mut() {
            auto.on = picked.is_none();
        }
        if let Some(step) = picked {
            *scale = step;
        }
    }
    Ok(())
}

/// Whether edits go to all objects or to the one a click selected.
fn target_choice(
    ui: &mut egui::Ui,
    panel: &mut PanelState,
    selected: Option<Entity>,
    objects: &PanelObjects,
    texts: &Texts,
) {
    ui.horizontal(|ui| {
        let all = texts.get(text_id!("panel.all_objects"));
        ui.radio_value(&mut panel.selected_only, false, all);
        let name = selected
            .and_then(|e| objects.get(e).ok())
            .and_then(|(_, name, _)| name.map(|n| texts.object_name(n)))
            .unwrap_or_else(|| texts.get(text_id!("panel.click_an_object")).into());
        ui.add_enabled_ui(selected.is_some(), |ui| {
            let label = texts.fill(text_id!("panel.selected"), &[&name]);
            ui.radio_value(&mut panel.selected_only, true, label);
        });
    });
}

/// `C`, `Ka`, `Kd`, `Ks` and `n` of the material shown.
fn material_section(
    ui: &mut egui::Ui,
    material: &PhongMaterial,
    target: EditTarget,
    texts: &Texts,
    edits: &mut MessageWriter<Edit>,
) {
    let mut send = |field| {
        edits.write(Edit::Material(target, field));
    };
    let mut color = material.color.truncate().to_array();
    if ui.color_edit_button_rgb(&mut color).changed() {
        send(MaterialField::Color(Vec3::from_array(color)));
    }
    type Slider<'a> = (f32, RangeInclusive<f32>, &'a str, fn(f32) -> MaterialField);
    let sliders: [Slider; 4] = [
        (material.ka, limits::COEFFICIENT, "Ka", MaterialField::Ka),
        (material.kd, limits::COEFFICIENT, "Kd", MaterialField::Kd),
        (material.ks, limits::COEFFICIENT, "Ks", MaterialField::Ks),
        (
            material.shininess,
            limits::SHININESS,
            texts.get(text_id!("panel.shininess")),
            MaterialField::Shininess,
        ),
    ];
    for (mut value, range, label, field) in sliders {
        if ui.add(bounded(&mut value, range).text(label)).changed() {
            send(field(value));
        }
    }
}

/// The texture: on or off, which image (the object's own, or a built-in one) and the filter.
fn texture_section(
    ui: &mut egui::Ui,
    shows: Option<(TextureSource, TextureFilter)>,
    target: EditTarget,
    texts: &Texts,
    edits: &mut MessageWriter<Edit>,
) {
    let t = |id| texts.get(id);
    let mut choice = shows;
    ui.horizontal(|ui| {
        let mut on = choice.is_some();
        if ui.checkbox(&mut on, t(text_id!("panel.texture"))).changed() {
            choice = on.then_some((TextureSource::Own, TextureFilter::Linear));
        }
        if let Some((source, _)) = &mut choice {
            for option in TextureSource::ALL {
                let label = match option {
                    TextureSource::Own => t(text_id!("panel.own_image")),
                    TextureSource::Builtin("earth") => t(text_id!("panel.earth")),
                    TextureSource::Builtin(_) => t(text_id!("panel.checker")),
                };
                ui.radio_value(source, option, label);
            }
        }
    });
    if let Some((_, filter)) = &mut choice {
        ui.horizontal(|ui| {
            ui.label(t(text_id!("status.filter")));
            for option in TextureFilter::ALL {
                ui.radio_value(filter, option, t(option.label()));
            }
        });
    }
    if choice != shows {
        edits.write(Edit::Material(target, MaterialField::Texture(choice)));
    }
}

/// Which light the section edits, when the scene has more than one (the crane's headlamp).
fn light_choice(
    ui: &mut egui::Ui,
    panel: &mut PanelState,
    shown: Entity,
    lights: &[(Entity, &PhongLight, Option<&Name>)],
    texts: &Texts,
) {
    if lights.len() < 2 {
        return;
    }
    ui.horizontal(|ui| {
        for (entity, _, name) in lights {
            let label = name.map_or_else(|| entity.to_string(), |n| texts.object_name(n));
            if ui.radio(*entity == shown, label).clicked() {
                panel.light = Some(*entity);
            }
        }
    });
}

/// The light: on/off, colour, intensity, attenuation, and its kind with its direction and cone.
fn light_section(
    ui: &mut egui::Ui,
    target: LightTarget,
    light: &PhongLight,
    texts: &Texts,
    edits: &mut MessageWriter<Edit>,
) {
    let mut send = |field| {
        edits.write(Edit::Light(target, field));
    };
    let mut on = light.on;
    if ui
        .checkbox(&mut on, texts.get(text_id!("panel.light_on")))
        .changed()
    {
        send(LightField::On(on));
    }
    let mut color = light.color.to_array();
    if ui.color_edit_button_rgb(&mut color).changed() {
        send(LightField::Color(Vec3::from_array(color)));
    }
    let mut intensity = light.intensity;
    let slider =
        bounded(&mut intensity, limits::INTENSITY).text(texts.get(text_id!("panel.intensity")));
    if ui.add(slider).changed() {
        send(LightField::Intensity(intensity));
    }
    let attenuation = attenuation_choice(ui, light.attenuation, texts);
    if attenuation != light.attenuation && attenuation.coefficients() != Vec3::ZERO {
        send(LightField::Attenuation(attenuation));
    }
    let kind = kind_choice(ui, light.kind, texts);
    if kind != light.kind {
        send(LightField::Kind(kind));
    }
}

/// Point, directional or spot; a direction `D` (in the light's own frame) for the last two,
/// and a spot's inner and outer angles. A kind chosen anew starts pointing down, with
/// [`DEFAULT_SPOT_DEG`]'s cone.
fn kind_choice(ui: &mut egui::Ui, current: LightKind, texts: &Texts) -> LightKind {
    let direction = current.direction().unwrap_or(Vec3::NEG_Y);
    let (inner, outer) = match current {
        LightKind::Spot {
            inner_deg,
            outer_deg,
            ..
        } => (inner_deg, outer_deg),
        _ => DEFAULT_SPOT_DEG,
    };
    let mut kind = current;
    ui.horizontal(|ui| {
        ui.label(texts.get(text_id!("panel.light_kind")));
        for name in [
            LightKindName::Point,
            LightKindName::Directional,
            LightKindName::Spot,
        ] {
            if ui
                .radio(current.name() == name, texts.get(name.label()))
                .clicked()
            {
                kind = name.with(direction, (inner, outer));
            }
        }
    });
    let (mut d, mut inner, mut outer) = (direction, inner, outer);
    if current.direction().is_some() {
        ui.horizontal(|ui| {
            ui.label(texts.get(text_id!("panel.direction")));
            for (value, prefix) in [(&mut d.x, "x "), (&mut d.y, "y "), (&mut d.z, "z ")] {
                ui.add(
                    egui::DragValue::new(value)
                        .speed(0.02)
                        .range(-1.0..=1.0)
                        .prefix(prefix),
                );
            }
        });
    }
    if let LightKind::Spot { .. } = current {
        ui.horizontal(|ui| {
            ui.label(texts.get(text_id!("panel.cone")));
            ui.add(
                egui::DragValue::new(&mut inner)
                    .speed(0.5)
                    .range(limits::SPOT_ANGLE)
                    .suffix("°"),
            );
            ui.add(
                egui::DragValue::new(&mut outer)
                    .speed(0.5)
                    .range(limits::SPOT_ANGLE)
                    .suffix("°"),
            );
        });
    }
    if kind != current {
        return kind;
    }
    match current {
        LightKind::Point => current,
        LightKind::Directional { .. } => LightKind::Directional { direction: d },
        LightKind::Spot { .. } => LightKind::Spot {
            direction: d,
            inner_deg: inner.min(outer),
            outer_deg: outer,
        },
    }
}

/// None, `1/d` or quadratic, with the quadratic's three constants.
fn attenuation_choice(ui: &mut egui::Ui, current: Attenuation, texts: &Texts) -> Attenuation {
    let mut attenuation = current;
    ui.horizontal(|ui| {
        ui.label(texts.get(text_id!("panel.attenuation")));
        for mode in [
            AttenuationMode::None,
            AttenuationMode::InverseDistance,
            AttenuationMode::Quadratic,
        ] {
            let chosen = attenuation.mode() == mode;
            if ui.radio(chosen, texts.get(mode.label())).clicked() && !chosen {
                let k = Attenuation::DEFAULT_QUADRATIC.coefficients();
                attenuation = mode.with(k);
            }
        }
    });
    if let Attenuation::Quadratic {
        constant,
        linear,
        quadratic,
    } = &mut attenuation
    {
        ui.horizontal(|ui| {
            for (value, speed, prefix) in [
                (constant, 0.01, "kc "),
                (linear, 0.01, "kl "),
                (quadratic, 0.001, "kq "),
            ] {
                let drag = egui::DragValue::new(value)
                    .speed(speed)
                    .range(limits::ATTENUATION_CONSTANT)
                    .prefix(prefix);
                ui.add(drag);
            }
        });
    }
    attenuation
}

/// The shading mode, the term switches, the specular model, the formula with the current
/// numbers, and the reset.
fn formula_section(
    ui: &mut egui::Ui,
    material: &PhongMaterial,
    light: &PhongLight,
    settings: &LightingSettings,
    texts: &Texts,
    edits: &mut MessageWriter<Edit>,
) {
    let t = |id| texts.get(id);
    let mut mode = settings.shading;
    ui.horizontal(|ui| {
        ui.label(t(text_id!("panel.shading")));
        for m in ShadingMode::ALL {
            ui.radio_value(&mut mode, m, t(m.label()));
        }
    });
    if mode != settings.shading {
        edits.write(Edit::Shading(mode));
    }
    let mut options: LightingOptions = settings.options;
    ui.horizontal(|ui| {
        ui.checkbox(&mut options.ambient, t(text_id!("term.ambient")));
        ui.checkbox(&mut options.diffuse, t(text_id!("term.diffuse")));
        ui.checkbox(&mut options.specular, t(text_id!("term.specular")));
    });
    ui.horizontal(|ui| {
        ui.label(t(text_id!("panel.specular_model")));
        for model in [SpecularModel::Phong, SpecularModel::BlinnPhong] {
            ui.radio_value(&mut options.specular_model, model, t(model.label()));
        }
    });
    if options != settings.options {
        edits.write(Edit::Options(options));
    }
    // One term a line, never wrapped: a term is not cut in the middle of a vector.
    for line in formula_lines(material, light, &settings.options, texts) {
        ui.add(egui::Label::new(egui::RichText::new(line).monospace()).extend());
    }
    if ui.button(t(text_id!("panel.reset"))).clicked() {
        edits.write(Edit::Reset);
    }
}

/// The render scale: automatic (where the window has it) or one of the steps. Returns what was
/// picked: `Some(None)` automatic, `Some(Some(scale))` a step.
fn render_scale_choice(
    ui: &mut egui::Ui,
    scale: RenderScale,
    auto: Option<&AutoRenderScale>,
    texts: &Texts,
) -> Option<Option<RenderScale>> {
    let auto_on = auto.is_some_and(|auto| auto.on);
    let mut picked = None;
    ui.horizontal(|ui| {
        ui.label(texts.get(text_id!("render_scale.status")));
        egui::ComboBox::from_id_salt("render scale")
            .selected_text(super::render_scale_text(scale, auto, texts))
            .show_ui(ui, |ui| {
                if let Some(auto) = auto {
                    let at = auto.scale(window_size(ui));
                    let text = texts.fill(text_id!("render_scale.auto"), &[&at.0]);
                    if ui.selectable_label(auto_on, text).clicked() {
                        picked = Some(None);
                    }
                }
                for step in RenderScale::STEPS {
                    let on = !auto_on && scale.0 == step;
                    if ui.selectable_label(on, step.to_string()).clicked() {
                        picked = Some(Some(RenderScale(step)));
                    }
                }
            });
    });
    picked
}

/// The window's size in physical pixels, as egui sees it.
fn window_size(ui: &egui::Ui) -> UVec2 {
    let size = ui.ctx().content_rect().size() * ui.ctx().pixels_per_point();
    UVec2::new(size.x.round() as u32, size.y.round() as u32)
}

/// A slider over the whole range the command line accepts ([`limits`]); logarithmic, so the
/// everyday values near 0…1 get most of its length.
fn bounded(value: &mut f32, range: RangeInclusive<f32>) -> egui::Slider<'_> {
    egui::Slider::new(value, range)
        .logarithmic(true)
        .smallest_positive(0.01)
}

/// Bevy's frame-time diagnostics, smoothed: "frame 16.7 ms (60 fps)". The window draws only
/// when something changes, so while it is idle this is the time between the last frames drawn.
fn frame_time_text(diagnostics: &DiagnosticsStore, texts: &Texts) -> String {
    let value = |path| {
        diagnostics
            .get(path)
            .and_then(|diagnostic| diagnostic.smoothed())
    };
    match (
        value(&FrameTimeDiagnosticsPlugin::FRAME_TIME),
        value(&FrameTimeDiagnosticsPlugin::FPS),
    ) {
        (Some(ms), Some(fps)) => texts.fill(
            text_id!("panel.frame_time"),
            &[&format_args!("{ms:.1}"), &format_args!("{fps:.0}")],
        ),
        _ => texts
            .get(text_id!("panel.frame_time_measuring"))
            .to_string(),
    }
}

/// The formula written out with the current numbers, one term a line (the ambient term, the
/// diffuse term, the specular term, then the pixel), so that a line break never falls inside
/// a term:
///
/// ```text
/// I = 0.20·(1.00, 1.00, 1.00)
///   + (7.00, 7.00, 7.00)·1/d·0.80·max(N·L,0)
///   + (7.00, 7.00, 7.00)·1/d·0.50·max(V·R,0)^32
/// pixel = clamp(I × (1.00, 0.50, 0.20))
/// ```
pub fn formula_lines(
    material: &PhongMaterial,
    light: &PhongLight,
    options: &LightingOptions,
    texts: &Texts,
) -> [String; 4] {
    let ip = light.radiance();
    let ia = light.ambient_color();
    let distance_factor = match light.attenuation {
        Attenuation::None => "1".to_string(),
        Attenuation::InverseDistance => "1/d".to_string(),
        Attenuation::Quadratic {
            constant,
            linear,
            quadratic,
        } => format!("1/({constant:.2} + {linear:.2}·d + {quadratic:.3}·d²)"),
    };
    // A directional light has no distance, so no distance factor; a spot adds its cone's.
    let attenuation = match light.kind {
        LightKind::Point => distance_factor,
        LightKind::Directional { .. } => String::new(),
        LightKind::Spot { .. } => {
            format!("{distance_factor}·{}", texts.get(text_id!("formula.cone")))
        }
    };
    let highlight = match options.specular_model {
        SpecularModel::Phong => "V·R",
        SpecularModel::BlinnPhong => "N·H",
    };
    let vector = |v: Vec3| format!("({:.2}, {:.2}, {:.2})", v.x, v.y, v.z);
    let term = |on: bool, name: &str, text: String| {
        if on {
            text
        } else {
            texts.fill(text_id!("formula.term_off"), &[&texts.get(name)])
        }
    };
    let lit = |factor: String| match attenuation.as_str() {
        "" => format!("{}·{factor}", vector(ip)),
        _ => format!("{}·{attenuation}·{factor}", vector(ip)),
    };
    [
        format!(
            "I = {}",
            term(
                options.ambient,
                text_id!("term.ambient"),
                format!("{:.2}·{}", material.ka, vector(ia)),
            )
        ),
        format!(
            "  + {}",
            term(
                options.diffuse,
                text_id!("term.diffuse"),
                lit(format!("{:.2}·max(N·L,0)", material.kd)),
            )
        ),
        format!(
            "  + {}",
            term(
                options.specular,
                text_id!("term.specular"),
                lit(format!(
                    "{:.2}·max({highlight},0)^{:.0}",
                    material.ks, material.shininess
                )),
            )
        ),
        format!(
            "{} = clamp(I × {})",
            texts.get(text_id!("formula.pixel")),
            vector(material.color.truncate())
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::Lang;

    fn lines(options: LightingOptions, lang: Lang) -> [String; 4] {
        let material = PhongMaterial::with_color(Vec3::new(1.0, 0.5, 0.2));
        let light = PhongLight {
            attenuation: Attenuation::DEFAULT_QUADRATIC,
            ..default()
        };
        formula_lines(&material, &light, &options, &Texts::new(lang))
    }

    #[test]
    fn the_formula_shows_each_kinds_factors() {
        let material = PhongMaterial::with_color(Vec3::ONE);
        let texts = Texts::new(Lang::En);
        let options = LightingOptions::default();
        let of = |kind| {
            let light = PhongLight { kind, ..default() };
            formula_lines(&material, &light, &options, &texts)
        };
        let point = of(LightKind::Point);
        assert!(
            point[1].contains("·1/d·") && !point[1].contains("cone"),
            "{point:?}"
        );
        let directional = of(LightKind::Directional {
            direction: Vec3::NEG_Y,
        });
        // The same terms as the point light's, only without the distance factor.
        for line in 1..=2 {
            assert!(!directional[line].contains("1/d"), "{directional:?}");
            assert_eq!(
                directional[line],
                point[line].replace("·1/d·", "·"),
                "{directional:?}"
            );
        }
        let spot = of(LightKind::Spot {
            direction: Vec3::NEG_Y,
            inner_deg: 10.0,
            outer_deg: 20.0,
        });
        assert!(
            spot[1].contains("1/d·cone·") && spot[2].contains("1/d·cone·"),
            "{spot:?}"
        );
    }

    /// Each line is a whole term: its brackets close on the line they open on, so a panel
    /// that shows one line a row never cuts a vector in two.
    #[test]
    fn the_formula_breaks_only_between_terms() {
        for lang in Lang::ALL {
            for options in [
                LightingOptions::default(),
                LightingOptions {
                    diffuse: false,
                    specular_model: SpecularModel::BlinnPhong,
                    ..default()
                },
            ] {
                let lines = lines(options, lang);
                for line in &lines {
                    let mut depth = 0i32;
                    for c in line.chars() {
                        depth += match c {
                            '(' | '[' => 1,
                            ')' | ']' => -1,
                            _ => 0,
                        };
                        assert!(depth >= 0, "{line}");
                    }
                    assert_eq!(depth, 0, "a bracket left open: {line}");
                }
                assert!(lines[0].starts_with("I = "), "{lines:?}");
                assert!(lines[1].starts_with("  + ") && lines[2].starts_with("  + "));
            }
        }
    }

    #[test]
    fn a_term_switched_off_is_named_in_the_language_shown() {
        let off = LightingOptions {
            ambient: false,
            ..default()
        };
        assert_eq!(lines(off, Lang::En)[0], "I = [ambient: off]");
        assert_eq!(lines(off, Lang::Ko)[0], "I = [주변 조명: 꺼짐]");
        assert!(lines(LightingOptions::default(), Lang::Ko)[3].starts_with("픽셀 = clamp(I × "));
        assert!(lines(LightingOptions::default(), Lang::En)[2].contains("max(V·R,0)^"));
    }
}
