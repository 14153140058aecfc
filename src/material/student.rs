//! A student's formula in [`PhongMaterial`](super::PhongMaterial)'s pipeline (exercise mode):
//! the student's WGSL file becomes the shader module `phong_lab::student_N`, and a material
//! whose [`student`](super::PhongMaterial::student) is [`StudentFormula(N)`](StudentFormula)
//! is drawn by `shaders/exercise_material.wgsl`, which calls the module's `shade` per pixel
//! (or its `vertex_color` per vertex) in place of the course's formula. Meshes, lights,
//! textures and cameras are the material's as ever.

use bevy::{asset::uuid::Uuid, prelude::*, shader::ShaderImport};

/// Which student module a material draws with (any number; each is its own pipeline).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct StudentFormula(pub u32);

/// Which function the student's module defines.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StudentStage {
    /// `fn shade(fragment, light, material) -> vec3<f32>`, per pixel.
    Fragment,
    /// `fn vertex_color(vertex, light, material) -> vec3<f32>`, per vertex, interpolated.
    Vertex,
}

impl StudentStage {
    /// The function's name.
    pub fn function(self) -> &'static str {
        match self {
            StudentStage::Fragment => "shade",
            StudentStage::Vertex => "vertex_color",
        }
    }
}

const WRAPPER: &str = include_str!("../../shaders/exercise_material.wgsl");
const MODULE_IDS: u128 = 0x5f0d_2c1e_8a43_4b7e_9d61_0000_0000_0000;
const WRAPPER_IDS: u128 = 0x5f0d_2c1e_8a43_4b7e_9d61_1000_0000_0000;

fn handle(base: u128, formula: StudentFormula) -> Handle<Shader> {
    Handle::Uuid(Uuid::from_u128(base + u128::from(formula.0)), default())
}

/// The shader that draws materials of `formula` (vertex and fragment stages).
pub(crate) fn pipeline_shader(formula: StudentFormula) -> Handle<Shader> {
    handle(WRAPPER_IDS, formula)
}

/// What a student formula's material draws: the student's colour, or its difference from the
/// course's formula, amplified 32× (exercise mode's third view).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StudentView {
    /// The student's colour.
    Yours,
    /// `|yours − expected| × 32`.
    Difference,
}

/// Puts `source` (a student's file, already checked to compile) in place as `formula`'s
/// module, calling its `stage` function and drawing `view`; `path` names it in messages.
/// Installing again replaces it, and the pipelines that use it are compiled anew.
pub fn install_student_formula(
    shaders: &mut Assets<Shader>,
    formula: StudentFormula,
    source: &str,
    path: &str,
    stage: StudentStage,
    view: StudentView,
) {
    let module_path = format!("phong_lab::student_{}", formula.0);
    // The composer wants the import path in the text: one line in front (the student's lines
    // are checked, in their own numbers, before this; see `exercise::student_file`).
    let text = format!("#define_import_path {module_path}\n{source}");
    let mut module = Shader::from_wgsl(text, path.to_string());
    module.import_path = ShaderImport::Custom(module_path.clone());
    let import = format!("#import {module_path}::{}", stage.function());
    let mut defs = match stage {
        StudentStage::Fragment => Vec::new(),
        StudentStage::Vertex => vec!["STUDENT_VERTEX".into()],
    };
    if view == StudentView::Difference {
        defs.push("DIFFERENCE".into());
    }
    let wrapper = Shader::from_wgsl_with_defs(
        WRAPPER.replace("STUDENT_IMPORT", &import),
        format!("phong_lab/exercise_material_{}.wgsl", formula.0),
        defs,
    );
    let _ = shaders.insert(handle(MODULE_IDS, formula).id(), module);
    let _ = shaders.insert(pipeline_shader(formula).id(), wrapper);
}
