//! The note on a scene lit by a student's formula (`--formula FILE`): which formula draws
//! (`F6` flips it), the lights the course's formula lights because the file's exercise does not
//! cover their kind, and the file's compile error or absence while the last good version draws.

use bevy::prelude::*;
use bevy_egui::{EguiContexts, egui};

use crate::{
    exercise::scene_formula::FormulaFile,
    material::{LightingSettings, PhongLight, student::LoadedSceneFormula},
    scenes::Scene,
    text::Texts,
    text_id,
};

/// The note, at the bottom right, in every scene but exercise mode's own (which has its panel).
pub(super) fn formula_note(
    mut contexts: EguiContexts,
    file: Option<Res<FormulaFile>>,
    (loaded, settings): (Res<LoadedSceneFormula>, Res<LightingSettings>),
    scene: Res<State<Scene>>,
    lights: Query<&PhongLight>,
    texts: Res<Texts>,
) -> Result {
    let Some(file) = file else {
        return Ok(());
    };
    if *scene.get() == crate::exercise::window::SCENE {
        return Ok(());
    }
    let name = file.path.display().to_string();
    let on = settings.student_formula && loaded.formula.is_some();
    let lines = note_lines(&file, &loaded, on, &lights, &texts, &name);
    egui::Window::new(texts.get(text_id!("formula.title")))
        .anchor(egui::Align2::RIGHT_BOTTOM, [-8.0, -8.0])
        .resizable(false)
        .collapsible(true)
        .show(contexts.ctx_mut()?, |ui| {
            let red = egui::Color32::from_rgb(255, 110, 110);
            for (line, warn) in lines {
                if warn {
                    ui.colored_label(red, egui::RichText::new(line).monospace());
                } else {
                    ui.label(line);
                }
            }
        });
    Ok(())
}

/// The note's lines, each with whether it warns.
fn note_lines(
    file: &FormulaFile,
    loaded: &LoadedSceneFormula,
    on: bool,
    lights: &Query<&PhongLight>,
    texts: &Texts,
    name: &str,
) -> Vec<(String, bool)> {
    let mut lines = Vec::new();
    let drawing = if on {
        texts.fill(text_id!("formula.yours"), &[&name])
    } else {
        texts.get(text_id!("formula.course")).to_string()
    };
    lines.push((drawing, false));
    if let Some(formula) = loaded.formula.filter(|_| on) {
        for kind in formula.course_lit(lights.iter()) {
            let exercise = file.exercise.number;
            let kind = texts.get(kind.label());
            lines.push((
                texts.fill(text_id!("formula.course_lit"), &[&kind, &exercise]),
                false,
            ));
        }
    }
    if let Some(error) = &file.error {
        lines.push((texts.get(text_id!("formula.error_kept")).to_string(), true));
        lines.push((error.clone(), true));
    }
    if file.gone {
        lines.push((texts.fill(text_id!("formula.gone"), &[&name]), true));
    }
    lines
}
