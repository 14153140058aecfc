//! The lighting lab's switches for every Phong material at once: where the formula is
//! evaluated (the shading mode) and which of its terms are shown.

use bevy::prelude::*;

use crate::lighting::LightingOptions;

/// The lecture's three shading modes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum ShadingMode {
    /// One colour per triangle: the formula at its first vertex, with the face normal.
    Flat,
    /// The formula per vertex, the colours interpolated across the triangle.
    Gouraud,
    /// The normals interpolated, the formula per pixel (the default).
    #[default]
    Phong,
}

impl ShadingMode {
    /// In the order `F3` cycles through them.
    pub const ALL: [ShadingMode; 3] = [ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong];

    /// The text id of its name for people.
    pub fn label(self) -> &'static str {
        match self {
            ShadingMode::Flat => crate::text_id!("shading.flat"),
            ShadingMode::Gouraud => crate::text_id!("shading.gouraud"),
            ShadingMode::Phong => crate::text_id!("shading.phong"),
        }
    }

    /// Flat → Gouraud → Phong → Flat.
    pub fn next(self) -> ShadingMode {
        let index = Self::ALL.iter().position(|m| *m == self).unwrap_or(0);
        Self::ALL[(index + 1) % Self::ALL.len()]
    }
}

/// The shading mode and the term switches of every Phong material in the app. The shading
/// mode selects each material's pipeline; the switches travel with the lights, so switching a
/// term touches no material.
///
/// Insert it before the app runs to start with other settings; while it runs, change it with
/// the lighting lab's `Edit` messages (`lab::edits`; the keys and the control panel send them), so that
/// `Reset` can bring the start-up settings back.
#[derive(Resource, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LightingSettings {
    /// Where the formula is evaluated.
    pub shading: ShadingMode,
    /// Which terms are on, and the specular model.
    pub options: LightingOptions,
    /// The three modes side by side (`F5`, `render --compare`): flat | Gouraud | Phong, each in
    /// a third of the view, `shading` aside.
    pub compare: bool,
    /// Draw the scenes with the student's formula (`--formula FILE`, `F6`) where one is loaded
    /// ([`LoadedSceneFormula`](super::student::LoadedSceneFormula)); off: the course's.
    pub student_formula: bool,
}
