//! A student's exercise file lighting the scenes (`--formula FILE`, labs 20–22: "put lighting
//! into lab 15's and 17's scenes"): every scene's materials drawn with the student's function,
//! summed over the scene's lights; the lights of a kind the file's exercise does not cover lit by
//! the course's formula. The file is watched as in exercise mode: a save reloads it, a compile
//! error is kept for the window to show while the last good version draws, and a file that is
//! gone keeps the last good version too. `F6` switches to the course's formula and back.

use std::path::{Path, PathBuf};

use bevy::prelude::*;

use super::{
    Exercise,
    student_file::read_student_file,
    watch::{FileChange, FileWatch},
};
use crate::{
    AppSet,
    material::{
        LightingSettings, ShadingMode,
        student::{LoadedSceneFormula, SceneFormula, install_scene_formula},
    },
};

/// The student's file the scenes are lit by, and where it stands.
#[derive(Resource, Debug)]
pub struct FormulaFile {
    /// The exercise the file is for (its `NN-` prefix).
    pub exercise: &'static Exercise,
    /// The file, as given.
    pub path: PathBuf,
    /// Its last compile error (`FILE:LINE:COLUMN: message`); the last good version draws
    /// meanwhile.
    pub error: Option<String>,
    /// The file is not there; the last good version draws.
    pub gone: bool,
    watch: FileWatch,
}

/// How exercise `exercise`'s file lights a scene.
pub fn scene_formula_of(exercise: &Exercise) -> SceneFormula {
    SceneFormula {
        stage: exercise.stage,
        point: !exercise.spot,
        spot: exercise.spot,
        reads_texel: exercise.textured,
    }
}

/// The exercise a `--formula` file is for, from its name, or the one line saying how to name it.
pub fn exercise_of_formula(path: &Path) -> Result<&'static Exercise, String> {
    Exercise::of_file(path).ok_or_else(|| {
        format!(
            "error: invalid value for '--formula': {}: the name says which exercise the file is \
             for, NN-name.wgsl (04-distance.wgsl)",
            path.display()
        )
    })
}

/// Reads and checks `path` for `--formula` before any GPU work: its exercise, then the file.
pub fn check_formula_file(path: &Path) -> Result<&'static Exercise, String> {
    let exercise = exercise_of_formula(path)?;
    read_student_file(path, exercise.stage)?;
    Ok(exercise)
}

/// The scenes lit by `path`'s formula (already checked with [`check_formula_file`]): loaded at
/// start-up, watched after. An exercise 5 file starts in Gouraud shading, its own mode; `F3`
/// moves where its function is evaluated, as it moves the course's. `on` starts with the
/// student's formula drawing (exercise mode starts with it off, until `Tab` leaves it).
pub fn plugin(
    exercise: &'static Exercise,
    path: PathBuf,
    on: bool,
) -> impl Fn(&mut App) + Send + Sync + 'static {
    move |app: &mut App| {
        app.insert_resource(FormulaFile {
            exercise,
            path: path.clone(),
            error: None,
            gone: false,
            watch: FileWatch::default(),
        })
        .add_systems(PreStartup, watch_formula)
        .add_systems(Update, watch_formula.in_set(AppSet::Control));
        let mut settings = app.world_mut().resource_mut::<LightingSettings>();
        settings.student_formula = on;
        if on && exercise.stage == crate::material::student::StudentStage::Vertex {
            settings.shading = ShadingMode::Gouraud;
        }
    }
}

/// Installs each settled save that compiles; keeps the error of one that does not.
fn watch_formula(
    time: Res<Time<Real>>,
    mut file: ResMut<FormulaFile>,
    mut shaders: ResMut<Assets<Shader>>,
    mut loaded: ResMut<LoadedSceneFormula>,
) {
    let file = &mut *file;
    match file.watch.poll(time.delta(), &file.path) {
        Some(FileChange::Saved) => {
            file.gone = false;
            match read_student_file(&file.path, file.exercise.stage) {
                Ok(student) => {
                    let name = file.path.display().to_string();
                    let formula = scene_formula_of(file.exercise);
                    install_scene_formula(
                        &mut shaders,
                        &mut loaded,
                        &student.source,
                        &name,
                        formula,
                    );
                    file.error = None;
                }
                Err(line) => file.error = Some(line),
            }
        }
        Some(FileChange::Gone) => file.gone = true,
        None => {}
    }
}
