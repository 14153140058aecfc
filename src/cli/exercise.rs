//! `phong-lab exercise list | start N [--dir DIR]`: the exercises, and a student's starting
//! point. `start` writes `DIR/NN-name.wgsl` from the starter (never over an existing file) and
//! prints the lesson.

use serde_json::Value;

use super::{
    CliError,
    args::{ExerciseAction, ExerciseArgs, lang_or_locale},
    check::results_file,
};
use crate::{
    exercise::{EXERCISES, Exercise},
    text::Texts,
    text_id,
};

/// `phong-lab exercise`.
pub fn run(args: &ExerciseArgs) -> Result<(), CliError> {
    let mut texts = Texts::default();
    texts.set_lang(lang_or_locale(args.lang));
    match args.action {
        ExerciseAction::List => {
            print!("{}", list(args, &texts));
            Ok(())
        }
        ExerciseAction::Start => {
            let number = args.number.unwrap_or(1);
            let exercise = Exercise::get(number).expect("clap keeps N in 1…7");
            print!("{}", start(exercise, args, &texts)?);
            Ok(())
        }
    }
}

/// The seven, each with its title and where the student's file stands.
fn list(args: &ExerciseArgs, texts: &Texts) -> String {
    let checked: serde_json::Map<String, Value> = std::fs::read_to_string(results_file(&args.dir))
        .ok()
        .and_then(|text| serde_json::from_str(&text).ok())
        .unwrap_or_default();
    let mut out = format!("{}\n\n", texts.get(text_id!("exercise.list.heading")));
    for exercise in &EXERCISES {
        let file = exercise.file_name();
        let state = if !args.dir.join(&file).is_file() {
            text_id!("exercise.list.no_file")
        } else {
            match checked.get(&file).map(|r| r["pass"] == true) {
                Some(true) => text_id!("exercise.list.passed"),
                Some(false) => text_id!("exercise.list.failed"),
                None => text_id!("exercise.list.unchecked"),
            }
        };
        out += &format!(
            "{}. {} — {} ({})\n",
            exercise.number,
            texts.get(exercise.title),
            args.dir.join(&file).display(),
            texts.get(state)
        );
    }
    out
}

/// Writes the starter unless the file is there, and returns what to print: the title, the
/// lesson and what was written.
fn start(exercise: &Exercise, args: &ExerciseArgs, texts: &Texts) -> Result<String, CliError> {
    let path = args.dir.join(exercise.file_name());
    let shown = path.display().to_string();
    let note = if path.exists() {
        texts.fill(text_id!("exercise.start.kept"), &[&shown])
    } else {
        std::fs::create_dir_all(&args.dir).map_err(|e| {
            CliError::failed(format!("error: could not make {}: {e}", args.dir.display()))
        })?;
        std::fs::write(&path, exercise.starter)
            .map_err(|e| CliError::failed(format!("error: could not write {shown}: {e}")))?;
        texts.fill(text_id!("exercise.start.written"), &[&shown])
    };
    Ok(format!(
        "{}. {}\n\n{}\n\n{note}\n",
        exercise.number,
        texts.get(exercise.title),
        texts.get(exercise.lesson)
    ))
}
