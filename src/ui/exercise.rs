//! The exercise window's words: each third labelled (yours | expected | difference), and a
//! panel at the right with the lesson, the compile error when the file has one, and the
//! grader's verdict for the last good save.

use bevy::prelude::*;
use bevy_egui::{EguiContexts, egui};

use crate::{
    exercise::window::{ExerciseStatus, ExerciseWindow},
    text::Texts,
    text_id,
};

/// The labels and the panel, while the window is in exercise mode.
pub(super) fn exercise_panel(
    mut contexts: EguiContexts,
    window: Option<Res<ExerciseWindow>>,
    status: Option<Res<ExerciseStatus>>,
    scene: Res<State<crate::scenes::Scene>>,
    texts: Res<Texts>,
) -> Result {
    let (Some(window), Some(status)) = (window, status) else {
        return Ok(());
    };
    // After `Tab`, the scenes are shown, with the formula's note instead.
    if *scene.get() != crate::exercise::window::SCENE {
        return Ok(());
    }
    let ctx = contexts.ctx_mut()?;
    let width = ctx.content_rect().width();
    let views = [
        text_id!("exercise.view.yours"),
        text_id!("exercise.view.expected"),
        text_id!("exercise.view.difference"),
    ];
    for (index, label) in views.into_iter().enumerate() {
        let centre = width * (2 * index + 1) as f32 / 6.0;
        egui::Area::new(egui::Id::new(("exercise view", index)))
            .anchor(egui::Align2::CENTER_TOP, [centre - width / 2.0, 8.0])
            .interactable(false)
            .show(ctx, |ui| {
                let text = egui::RichText::new(texts.get(label))
                    .size(18.0)
                    .color(egui::Color32::WHITE)
                    .background_color(egui::Color32::from_black_alpha(160));
                ui.label(text);
            });
    }
    let exercise = window.exercise;
    egui::Window::new(format!(
        "{}. {}",
        exercise.number,
        texts.get(exercise.title)
    ))
    .anchor(egui::Align2::RIGHT_BOTTOM, [-8.0, -8.0])
    .max_height(ctx.content_rect().height() * 0.38)
    .default_width(420.0)
    .show(ctx, |ui| {
        ui.label(egui::RichText::new(window.file.display().to_string()).monospace());
        ui.separator();
        ui.strong(texts.get(text_id!("exercise.panel.verdict")));
        let red = egui::Color32::from_rgb(255, 110, 110);
        if let Some(error) = &status.error {
            ui.colored_label(red, texts.get(text_id!("exercise.panel.compile_error")));
            ui.label(egui::RichText::new(error).monospace().color(red));
        }
        if status.gone {
            let name = window.file.display().to_string();
            ui.colored_label(red, texts.fill(text_id!("formula.gone"), &[&name]));
        }
        match &status.verdict {
            _ if status.checking => {
                ui.label(texts.get(text_id!("exercise.panel.checking")));
            }
            Some((verdict, passed)) => {
                let color = if *passed {
                    egui::Color32::from_rgb(120, 230, 120)
                } else {
                    red
                };
                // egui's fonts have no arrow.
                ui.colored_label(color, verdict.replace("→ ", ""));
            }
            None => {}
        }
        ui.separator();
        egui::CollapsingHeader::new(texts.get(text_id!("exercise.panel.lesson")))
            .default_open(true)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .max_height(220.0)
                    .show(ui, |ui| {
                        ui.label(texts.get(exercise.lesson));
                    });
            });
    });
    Ok(())
}
