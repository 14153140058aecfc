//! The window's interface (bevy_egui): the help overlay (the active scene's keys, straight from
//! its keymap, and the state they change), the control panel, the formula inspector,
//! screenshots, and any shader error.

mod curves;
mod exercise;
pub(crate) mod fonts;
mod formula;
mod inspector;
mod panel;
mod redraw;
mod screenshot;

use bevy::{
    camera::CameraOutputMode,
    core_pipeline::tonemapping::{DebandDither, Tonemapping},
    prelude::*,
    render::{render_resource::BlendState, view::Msaa},
};
use bevy_egui::{
    EguiContexts, EguiGlobalSettings, EguiPlugin, EguiPrimaryContextPass, PrimaryEguiContext, egui,
};

use crate::{
    AppSet,
    input::{
        GLOBAL_KEYS, GlobalAction, HelpVisible,
        keymap::{KeyboardTaken, Triggered, help_lines},
    },
    lab::compare::CompareArea,
    material::{
        AutoRenderScale, LightingSettings, RenderScale, render_scale::FullScaleFrame,
        shader_guard::ShaderStatus,
    },
    scenes::{Scene, SceneRegistry, kit::status::StatusLines},
    text::Texts,
    text_id,
};

/// The egui overlay; only the windowed app adds it (headless renders show the scene alone).
pub(crate) fn plugin(app: &mut App) {
    redraw::plugin(app);
    app.add_plugins(EguiPlugin::default())
        .add_systems(Startup, spawn_interface_camera)
        .init_resource::<panel::PanelState>()
        .init_resource::<screenshot::LastScreenshot>()
        .init_resource::<HelpOverlayEdge>()
        .add_systems(
            Update,
            (
                keyboard_to_text_fields.before(AppSet::Input),
                (ui_keys, inspector::click_to_inspect).in_set(AppSet::Control),
                follow_window_size.after(ui_keys).in_set(AppSet::Control),
                make_room_for_the_interface.in_set(AppSet::Simulation),
            ),
        )
        .add_systems(PostUpdate, inspector::draw_vectors)
        .add_systems(
            EguiPrimaryContextPass,
            (
                fonts::install_fonts,
                help_overlay,
                compare_labels,
                exercise::exercise_panel,
                formula::formula_note,
                recording_badge,
                shader_error_banner,
                panel::control_panel,
                inspector::inspector_window,
            )
                .chain(),
        );
    // The overlay has a camera of its own (see `spawn_interface_camera`), not egui's default
    // of the app's first camera (a scene's, gone with the first scene).
    app.world_mut()
        .resource_mut::<EguiGlobalSettings>()
        .auto_create_primary_context = false;
}

/// While a text field of the interface has focus, the keymaps leave the keys to it. Another
/// widget with focus (a collapsing header, a button that `Tab` moved to) leaves them to the
/// keymaps: `q`, `Esc` and `Tab` keep working.
fn keyboard_to_text_fields(mut contexts: EguiContexts, mut taken: ResMut<KeyboardTaken>) {
    let wants = contexts.ctx_mut().is_ok_and(|ctx| {
        let focused = ctx.memory(|memory| memory.focused());
        focused.is_some_and(|id| egui::TextEdit::load_state(ctx, id).is_some())
    });
    if taken.0 != wants {
        taken.0 = wants;
    }
}

/// The interface's own camera, over the whole window and above every scene camera: egui draws
/// into its picture (sRGB, as egui's pipeline is built for), which is laid over the scene's.
/// The scene cameras keep theirs for the formula's bytes (see
/// `material::window_plugin`), and a scene with several views keeps one interface.
fn spawn_interface_camera(mut commands: Commands) {
    commands.spawn((
        Name::new("interface camera"),
        Camera2d,
        Camera {
            order: 100,
            clear_color: ClearColorConfig::Custom(Color::NONE),
            // egui's picture holds premultiplied colours over transparent black.
            output_mode: CameraOutputMode::Write {
                blend_state: Some(BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                clear_color: ClearColorConfig::None,
            },
            ..default()
        },
        Tonemapping::None,
        DebandDither::Disabled,
        Msaa::Off,
        PrimaryEguiContext,
    ));
}

/// A red dot and "REC 3.2 s" at the top right while a play is recorded (`F8`), redrawn every frame so
/// the recorded times are the scene's own; after, "play saved: …" with the last file's name.
fn recording_badge(
    mut contexts: EguiContexts,
    recorder: Option<Res<crate::play::record::Recorder>>,
    texts: Res<Texts>,
    mut redraw: MessageWriter<bevy::window::RequestRedraw>,
) -> Result {
    let Some(recorder) = recorder else {
        return Ok(());
    };
    let text = if recorder.is_recording() {
        redraw.write(bevy::window::RequestRedraw);
        texts.fill(
            text_id!("record.on"),
            &[&format!("{:.1}", recorder.seconds())],
        )
    } else if let Some((play, _)) = &recorder.saved {
        let name = play.file_name().unwrap_or_default().to_string_lossy();
        texts.fill(text_id!("record.saved"), &[&name])
    } else {
        return Ok(());
    };
    let ctx = contexts.ctx_mut()?;
    egui::Area::new(egui::Id::new("recording"))
        .anchor(egui::Align2::RIGHT_TOP, [-12.0, 12.0])
        .show(ctx, |ui| {
            let red = egui::Color32::from_rgb(230, 40, 40);
            ui.horizontal(|ui| {
                if recorder.is_recording() {
                    // A recorder's red dot, drawn: the fonts have no ●.
                    let size = egui::vec2(14.0, 14.0);
                    let (dot, _) = ui.allocate_exact_size(size, egui::Sense::hover());
                    ui.painter().circle_filled(dot.center(), 6.0, red);
                    ui.label(egui::RichText::new(text).color(red).strong());
                } else {
                    ui.label(egui::RichText::new(text).color(egui::Color32::LIGHT_GRAY));
                }
            });
        });
    Ok(())
}

/// The window-only keys: the control panel and screenshots.
fn ui_keys(
    mut triggered: MessageReader<Triggered<GlobalAction>>,
    mut panel: ResMut<panel::PanelState>,
    mut last: ResMut<screenshot::LastScreenshot>,
    (mut scale, mut full): (ResMut<RenderScale>, ResMut<FullScaleFrame>),
    mut auto: Option<ResMut<AutoRenderScale>>,
    mut commands: Commands,
) {
    for Triggered(action) in triggered.read() {
        match action {
            GlobalAction::TogglePanel => panel.open = !panel.open,
            GlobalAction::Screenshot => {
                // The screenshot's frame is drawn at full resolution, whatever the scale.
                full.0 = true;
                screenshot::take_screenshot(&mut commands, &mut last);
            }
            GlobalAction::NextRenderScale => next_render_scale(&mut scale, auto.as_deref_mut()),
            _ => {}
        }
    }
}

/// `F7`: automatic, then each step from 1 down, then automatic again (without automatic, the
/// steps alone).
fn next_render_scale(scale: &mut RenderScale, auto: Option<&mut AutoRenderScale>) {
    match auto {
        Some(auto) if auto.on => {
            auto.on = false;
            *scale = RenderScale(RenderScale::STEPS[0]);
        }
        Some(auto) if scale.next().0 > scale.0 => auto.on = true,
        _ => *scale = scale.next(),
    }
}

/// While the render scale is automatic, keeps it at the one for the window's size (a resized or
/// moved-to-another-screen window draws as many pixels as before).
fn follow_window_size(
    auto: Option<Res<AutoRenderScale>>,
    windows: Query<&Window, With<bevy::window::PrimaryWindow>>,
    mut scale: ResMut<RenderScale>,
) {
    let (Some(auto), Ok(window)) = (auto.filter(|auto| auto.on), windows.single()) else {
        return;
    };
    let size = window.physical_size();
    if size.cmpgt(UVec2::ZERO).all() {
        scale.set_if_neq(auto.scale(size));
    }
}

/// The render scale as the window says it: "0.375 (auto)", or the chosen "0.5".
pub(crate) fn render_scale_text(
    scale: RenderScale,
    auto: Option<&AutoRenderScale>,
    texts: &Texts,
) -> String {
    match auto {
        Some(auto) if auto.on => texts.fill(text_id!("render_scale.auto"), &[&scale.0]),
        _ => scale.0.to_string(),
    }
}

/// The share of the window's height the compared views take while the help overlay or the
/// panel is open: these sit in the band below the views, so that they cover none of them.
const COMPARED_VIEWS_HEIGHT: f32 = 0.6;

/// While comparing, the views keep to the top of the window whenever the interface needs the
/// band below them.
fn make_room_for_the_interface(
    help: Res<HelpVisible>,
    panel: Res<panel::PanelState>,
    mut area: ResMut<CompareArea>,
) {
    let height = if help.0 || panel.open {
        COMPARED_VIEWS_HEIGHT
    } else {
        1.0
    };
    area.set_if_neq(CompareArea { height });
}

/// The height of the band below the compared views, in egui's points (none when the views
/// take the whole window).
fn band_below_views(ctx: &egui::Context, area: &CompareArea) -> Option<f32> {
    let height = ctx.content_rect().height();
    (area.height < 1.0).then_some(height * (1.0 - area.height))
}

/// Puts an overlay window in its `corner` of the window (left or right, at the top), or, while
/// comparing, on the same side of the band below the views, scrolling in it.
fn place_overlay<'a>(
    window: egui::Window<'a>,
    ctx: &egui::Context,
    corner: egui::Align2,
    compare: Option<&CompareArea>,
) -> egui::Window<'a> {
    let x = if corner == egui::Align2::RIGHT_TOP {
        -8.0
    } else {
        8.0
    };
    match compare.and_then(|area| band_below_views(ctx, area)) {
        Some(height) => {
            let bottom = egui::Align2([corner.x(), egui::Align::Max]);
            window
                .anchor(bottom, [x, -8.0])
                .vscroll(true)
                .max_height(height - 48.0)
        }
        None => window.anchor(corner, [x, 8.0]),
    }
}

/// While comparing, each third of the window says which mode it shows, at its bottom.
fn compare_labels(
    mut contexts: EguiContexts,
    settings: Res<LightingSettings>,
    area: Res<CompareArea>,
    texts: Res<Texts>,
) -> Result {
    if !settings.compare {
        return Ok(());
    }
    let ctx = contexts.ctx_mut()?;
    let width = ctx.content_rect().width();
    let below = band_below_views(ctx, &area).unwrap_or(0.0);
    for (index, mode) in crate::lab::compare::COMPARED_MODES.iter().enumerate() {
        let centre = width * (2 * index + 1) as f32 / 6.0;
        egui::Area::new(egui::Id::new(("compare label", index)))
            .anchor(
                egui::Align2::CENTER_BOTTOM,
                [centre - width / 2.0, -12.0 - below],
            )
            .interactable(false)
            .show(ctx, |ui| {
                let label = egui::RichText::new(texts.get(compare_label(*mode)))
                    .size(18.0)
                    .color(egui::Color32::WHITE)
                    .background_color(egui::Color32::from_black_alpha(160));
                ui.label(label);
            });
    }
    Ok(())
}

/// The label of a view while comparing: "flat shading", "플랫 셰이딩"…
pub(crate) fn compare_label(mode: crate::material::ShadingMode) -> &'static str {
    use crate::material::ShadingMode;
    match mode {
        ShadingMode::Flat => text_id!("compare.flat"),
        ShadingMode::Gouraud => text_id!("compare.gouraud"),
        ShadingMode::Phong => text_id!("compare.phong"),
    }
}

fn shader_error_banner(
    mut contexts: EguiContexts,
    status: Res<ShaderStatus>,
    texts: Res<Texts>,
) -> Result {
    if status.is_ok() {
        return Ok(());
    }
    egui::Window::new(texts.get(text_id!("shader.title")))
        .anchor(egui::Align2::CENTER_BOTTOM, [0.0, -8.0])
        .resizable(false)
        .show(contexts.ctx_mut()?, |ui| {
            let red = egui::Color32::from_rgb(255, 110, 90);
            if !status.rejected.is_empty() {
                ui.colored_label(red, texts.get(text_id!("shader.rejected")));
                for error in &status.rejected {
                    ui.monospace(error);
                }
            }
            if !status.deleted.is_empty() {
                ui.colored_label(red, texts.get(text_id!("shader.deleted")));
                for file in &status.deleted {
                    ui.monospace(file);
                }
            }
            if !status.failing.is_empty() {
                ui.colored_label(red, texts.get(text_id!("shader.failing")));
                for error in &status.failing {
                    ui.monospace(error);
                }
            }
        });
    Ok(())
}

/// Where the help overlay ends on the right (0 while hidden), so the inspector opens beside
/// it rather than over it.
#[derive(Resource, Default, Debug, Clone, Copy)]
struct HelpOverlayEdge(f32);

fn help_overlay(
    mut contexts: EguiContexts,
    mut edge: ResMut<HelpOverlayEdge>,
    (visible, settings, area): (Res<HelpVisible>, Res<LightingSettings>, Res<CompareArea>),
    (scale, auto): (Res<RenderScale>, Option<Res<AutoRenderScale>>),
    (scene, registry): (Res<State<Scene>>, Res<SceneRegistry>),
    status: Res<StatusLines>,
    texts: Res<Texts>,
) -> Result {
    if !visible.0 {
        edge.0 = 0.0;
        return Ok(());
    }
    let ctx = contexts.ctx_mut()?;
    let info = registry.get(*scene.get());
    let title = texts.get(info.map_or(scene.get().name(), |info| info.title));
    // The title inside the window, not on its bar: a bar is cut to the width of the content.
    let window = egui::Window::new(texts.get(text_id!("help.title")));
    // The exercise window's three views are laid out as the compared ones.
    let split = settings.compare || *scene.get() == crate::exercise::window::SCENE;
    let compare = split.then_some(&*area);
    let shown = place_overlay(window, ctx, egui::Align2::LEFT_TOP, compare)
        .resizable(false)
        .collapsible(true)
        .show(ctx, |ui| {
            ui.heading(title);
            let lines = info.map(|info| info.help.clone()).unwrap_or_default();
            egui::Grid::new("keys").striped(true).show(ui, |ui| {
                for line in lines.iter().chain(help_lines(GLOBAL_KEYS).iter()) {
                    ui.monospace(line.keys_text());
                    ui.label(line.action_text(&texts));
                    ui.end_row();
                }
            });
            ui.separator();
            egui::Grid::new("status").show(ui, |ui| {
                for (label, value) in &status.0 {
                    ui.label(label);
                    ui.monospace(value);
                    ui.end_row();
                }
                ui.label(texts.get(text_id!("render_scale.status")));
                let scale = render_scale_text(*scale, auto.as_deref(), &texts);
                ui.monospace(format!("{scale} (F7)"));
                ui.end_row();
            });
        });
    edge.0 = shown.map_or(0.0, |shown| shown.response.rect.right());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{lab::compare::COMPARED_MODES, text::Lang};

    /// `F7` goes from automatic through every step, largest first, and back to automatic.
    #[test]
    fn f7_cycles_auto_then_the_steps() {
        let mut auto = AutoRenderScale::new(true, wgpu::DeviceType::Cpu);
        let mut scale = auto.scale(UVec2::new(1280, 720));
        let mut seen = Vec::new();
        for _ in 0..6 {
            next_render_scale(&mut scale, Some(&mut auto));
            seen.push(if auto.on { None } else { Some(scale.0) });
        }
        let steps = RenderScale::STEPS.map(Some);
        assert_eq!(seen[..5], steps);
        assert_eq!(seen[5], None, "after the smallest step: automatic");
        let mut scale = RenderScale(0.25);
        next_render_scale(&mut scale, None);
        assert_eq!(scale.0, 1.0, "without automatic, the steps alone");
    }

    /// The split's views say, left to right, the modes they show, in English and in the
    /// lecture's Korean terms.
    #[test]
    fn the_views_are_labelled_left_to_right_in_both_languages() {
        for (lang, expected) in [
            (
                Lang::En,
                ["flat shading", "Gouraud shading", "Phong shading"],
            ),
            (Lang::Ko, ["플랫 셰이딩", "고라우드 셰이딩", "퐁 셰이딩"]),
        ] {
            let texts = Texts::new(lang);
            let labels = COMPARED_MODES.map(|mode| texts.get(compare_label(mode)).to_string());
            assert_eq!(labels, expected);
        }
    }
}
