//! The on-screen help (bevy_egui): the active scene's keys, straight from its keymap, and the
//! state they change.

use bevy::prelude::*;
use bevy_egui::{
    EguiContexts, EguiGlobalSettings, EguiPlugin, EguiPrimaryContextPass, PrimaryEguiContext, egui,
};

use crate::{
    input::{
        GLOBAL_KEYS, HelpVisible,
        keymap::{Held, SceneKeymaps, help_lines},
    },
    scenes::{Scene, status::StatusLines},
};

/// The egui overlay; only the windowed app adds it (headless renders show the scene alone).
pub fn plugin(app: &mut App) {
    app.add_plugins(EguiPlugin::default())
        .add_observer(attach_overlay_to_scene_camera)
        .add_systems(EguiPrimaryContextPass, help_overlay);
    // Each scene brings its own camera, so the overlay follows whichever one is live, rather
    // than egui's default of the app's first camera (gone with the first scene).
    app.world_mut()
        .resource_mut::<EguiGlobalSettings>()
        .auto_create_primary_context = false;
}

fn attach_overlay_to_scene_camera(add: On<Add, Camera3d>, mut commands: Commands) {
    commands.entity(add.entity).insert(PrimaryEguiContext);
}

fn help_overlay(
    mut contexts: EguiContexts,
    visible: Res<HelpVisible>,
    scene: Res<State<Scene>>,
    keymaps: Res<SceneKeymaps>,
    status: Res<StatusLines>,
) -> Result {
    if !visible.0 {
        return Ok(());
    }
    let ctx = contexts.ctx_mut()?;
    egui::Window::new(format!("{} — keys", scene.get().title()))
        .anchor(egui::Align2::LEFT_TOP, [8.0, 8.0])
        .resizable(false)
        .collapsible(true)
        .show(ctx, |ui| {
            let lines = keymaps.0.get(scene.get()).cloned().unwrap_or_default();
            egui::Grid::new("keys").striped(true).show(ui, |ui| {
                for line in lines.iter().chain(help_lines(GLOBAL_KEYS).iter()) {
                    ui.monospace(&line.key);
                    let held = if line.held == Held::Repeats {
                        " (held: repeats)"
                    } else {
                        ""
                    };
                    ui.label(format!("{}{held}", line.label));
                    ui.end_row();
                }
            });
            if !status.0.is_empty() {
                ui.separator();
                egui::Grid::new("status").show(ui, |ui| {
                    for (label, value) in &status.0 {
                        ui.label(label);
                        ui.monospace(value);
                        ui.end_row();
                    }
                });
            }
        });
    Ok(())
}
