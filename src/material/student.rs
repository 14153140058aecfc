//! A student's formula in [`PhongMaterial`](super::PhongMaterial)'s pipeline (exercise mode):
//! the student's WGSL file becomes the shader module `phong_lab::student_N`, and a material
//! whose [`student`](super::PhongMaterial::student) is [`StudentFormula(N)`](StudentFormula)
//! is drawn by `shaders/exercise_material.wgsl`, which calls the module's `shade` per pixel
//! (or its `vertex_color` per vertex) in place of the course's formula. Meshes, lights,
//! textures and cameras are the material's as ever.
//!
//! The scenes can be drawn with one student's formula too (`--formula FILE`, labs 20–22):
//! [`install_scene_formula`] compiles `shaders/phong.wgsl` again with the student's function
//! summed over the scene's lights (`shaders/student_lights.wgsl`), and every scene material
//! draws with it while [`LightingSettings::student_formula`](super::LightingSettings) is on.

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
const STUDENT_LIGHTS: &str = include_str!("../../shaders/student_lights.wgsl");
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

/// How a student's formula lights a scene: which function it defines, which kinds of light
/// its exercise covers (the others are lit by the course's formula), and whether it reads the
/// texel itself (exercise 6) or gets `C` with the texel already in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SceneFormula {
    /// The function the file defines.
    pub stage: StudentStage,
    /// It lights point lights (exercises 1–6).
    pub point: bool,
    /// It lights spots (exercise 7).
    pub spot: bool,
    /// It multiplies `texel(uv)` into `C` itself (exercise 6).
    pub reads_texel: bool,
}

impl SceneFormula {
    /// Whether it lights lights of `kind`.
    pub fn covers(&self, kind: crate::lighting::LightKindName) -> bool {
        use crate::lighting::LightKindName;
        match kind {
            LightKindName::Point => self.point,
            LightKindName::Spot => self.spot,
            LightKindName::Directional => false,
        }
    }

    /// The kinds among `lights` it does not cover, which the course's formula lights, in the
    /// order point, directional, spot.
    pub fn course_lit<'a>(
        &self,
        lights: impl IntoIterator<Item = &'a super::PhongLight>,
    ) -> Vec<crate::lighting::LightKindName> {
        let mut kinds: Vec<_> = lights
            .into_iter()
            .map(|light| light.kind.name())
            .filter(|kind| !self.covers(*kind))
            .collect();
        kinds.sort_by_key(|kind| *kind as u8);
        kinds.dedup();
        kinds
    }
}

/// The student's formula the scenes can draw with ([`install_scene_formula`] sets it).
#[derive(Resource, Clone, Debug, Default, PartialEq, Eq)]
pub struct LoadedSceneFormula {
    /// The formula; `None`: none is loaded, and the scenes draw with the course's.
    pub formula: Option<SceneFormula>,
    /// The file it was read from, as given.
    pub file: String,
}

const SCENE_MODULE: u128 = 0x5f0d_2c1e_8a43_4b7e_9d61_2000_0000_0000;
const SCENE_LIGHTS: u128 = 0x5f0d_2c1e_8a43_4b7e_9d61_2000_0000_0001;
const SCENE_PIPELINE: u128 = 0x5f0d_2c1e_8a43_4b7e_9d61_2000_0000_0002;
const SCENE_MODULE_PATH: &str = "phong_lab::scene_student";

/// The shader the scenes' materials draw with while the student's formula is on.
pub(crate) fn scene_pipeline_shader() -> Handle<Shader> {
    Handle::Uuid(Uuid::from_u128(SCENE_PIPELINE), default())
}

/// `phong.wgsl` with the import of the module that sums the student's function over the lights.
fn scene_pipeline_source() -> String {
    let phong = std::str::from_utf8(super::shaders::PHONG.source()).expect("phong.wgsl is UTF-8");
    let marker = "\n// STUDENT_LIGHTS_IMPORT\n";
    assert!(
        phong.contains(marker),
        "phong.wgsl lost its {marker:?} line"
    );
    phong.replace(
        marker,
        "\n#import phong_lab::student_lights::{sum as student_lights_sum}\n",
    )
}

/// Puts `source` (a student's file, already checked to compile) in place as the scenes' formula,
/// and records `formula` in [`LoadedSceneFormula`]; `path` names it in messages. Installing
/// again replaces it, and the scenes' pipelines that use it are compiled anew.
pub fn install_scene_formula(
    shaders: &mut Assets<Shader>,
    loaded: &mut LoadedSceneFormula,
    source: &str,
    path: &str,
    formula: SceneFormula,
) {
    let text = format!("#define_import_path {SCENE_MODULE_PATH}\n{source}");
    let mut module = Shader::from_wgsl(text, path.to_string());
    module.import_path = ShaderImport::Custom(SCENE_MODULE_PATH.into());
    let function = format!("scene_student::{}", formula.stage.function());
    let lights = STUDENT_LIGHTS
        .replace("STUDENT_IMPORT", &format!("#import {SCENE_MODULE_PATH}"))
        .replace("STUDENT_FUNCTION", &function);
    let mut lights = Shader::from_wgsl(lights, "phong_lab/student_lights.wgsl");
    lights.import_path = ShaderImport::Custom("phong_lab::student_lights".into());
    let pipeline = Shader::from_wgsl(scene_pipeline_source(), "phong_lab/phong_student.wgsl");
    let id = |uuid| AssetId::<Shader>::Uuid {
        uuid: Uuid::from_u128(uuid),
    };
    let _ = shaders.insert(id(SCENE_MODULE), module);
    let _ = shaders.insert(id(SCENE_LIGHTS), lights);
    let _ = shaders.insert(scene_pipeline_shader().id(), pipeline);
    loaded.formula = Some(formula);
    loaded.file = path.to_string();
}
