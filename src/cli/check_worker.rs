//! The grader's GPU side, in a process of its own (`check --worker`, started by `check`): one
//! headless app with the grader's scene for every file it is given. Before each file it prints
//! a [`Started`] line (the parent's clock starts there), after it the file's [`FileResult`], so
//! that the parent can stop it at the time limit.

use std::path::{Path, PathBuf};

use bevy::prelude::*;

use crate::{
    PhongLabPlugin,
    exercise::{
        Exercise,
        cases::Case,
        grader::{DrawnCase, Grader, VIEW, WIDTH, difference, grader_scene},
        report::{FileResult, Started},
        student_file::StudentFile,
    },
    headless::HeadlessApp,
    material::student::StudentStage,
    text::Texts,
};

/// The worker's grader: one headless app, with `extend`'s plugins (an outside crate's).
pub struct CheckBench {
    grader: Grader<HeadlessApp>,
}

impl CheckBench {
    /// The app, its views spawned.
    pub fn new(extend: &dyn Fn(&mut App)) -> Self {
        let mut app = HeadlessApp::new(WIDTH, VIEW, |app| {
            app.add_plugins(PhongLabPlugin);
            extend(app);
            grader_scene(app);
        });
        // The views are spawned as the check scene is entered, in the first frame.
        app.step_frames(2);
        Self {
            grader: Grader::new(app),
        }
    }

    /// How much the diagnoses tell.
    pub fn set_hint(&mut self, hint: crate::exercise::repair::Hint) {
        self.grader.set_hint(hint);
    }

    /// Checks `file` for `exercise`, its PNGs in `out`: the result (an `error` in it when the
    /// file could not be checked).
    pub fn check(
        &mut self,
        exercise: &Exercise,
        file: &StudentFile,
        stage: StudentStage,
        out: Option<&Path>,
        texts: &Texts,
        window_view: Option<&Case>,
    ) -> FileResult {
        println!(
            "{}",
            serde_json::to_string(&Started {
                started: file.path.display().to_string(),
            })
            .expect("plain data")
        );
        let mut save = |case: &DrawnCase| match out {
            Some(out) => save_case(out, &file.path, case),
            None => Ok(()),
        };
        self.grader
            .check(exercise, file, stage, texts, window_view, &mut save)
    }
}

/// Case `number`'s yours / expected / difference PNGs under `out/<file's stem>/`.
fn save_case(out: &Path, file: &Path, case: &DrawnCase) -> Result<(), String> {
    let stem = file
        .file_stem()
        .map_or_else(|| "file".into(), |s| s.to_string_lossy().to_string());
    let folder: PathBuf = out.join(stem);
    let write_error =
        |e: &dyn std::fmt::Display| format!("error: could not write in {}: {e}", folder.display());
    std::fs::create_dir_all(&folder).map_err(|e| write_error(&e))?;
    let images = &case.images;
    let number = case.number;
    for (name, image) in [
        ("yours", &images.yours),
        ("expected", &images.expected),
        ("difference", &difference(images)),
    ] {
        image
            .save(folder.join(format!("case-{number}-{name}.png")))
            .map_err(|e| write_error(&e))?;
    }
    Ok(())
}
