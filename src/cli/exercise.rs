//! `phong-lab exercise list | start N [--dir DIR]`: the exercises, and a student's starting
//! point. `start` writes `DIR/NN-name.wgsl` from the starter (never over an existing file) and
//! prints the lesson.

use serde_json::Value;

use bevy::app::App;

use super::{
    CliError,
    args::{ExerciseArgs, lang_or_locale},
};
use crate::{
    exercise::{EXERCISES, Exercise, report::results_file},
    text::Texts,
    text_id,
};

/// What `phong-lab exercise` was asked to do.
enum Action {
    List,
    Start(&'static Exercise),
    Window(&'static Exercise, std::path::PathBuf),
}

/// The arguments as an action, or the one line for a mistake in them.
fn action(args: &ExerciseArgs) -> Result<Action, CliError> {
    let number = |text: &str| {
        text.parse::<u32>()
            .ok()
            .and_then(Exercise::get)
            .ok_or_else(|| {
                CliError::bad_argument(format!(
                    "error: invalid value '{text}' for the exercise: the exercises are 1 to 7"
                ))
            })
    };
    match (args.what.as_str(), &args.then) {
        ("list", None) => Ok(Action::List),
        ("start", Some(n)) => Ok(Action::Start(number(n)?)),
        ("start", None) => Err(CliError::bad_argument(
            "error: `exercise start` needs the exercise's number: phong-lab exercise start 1",
        )),
        ("list", Some(extra)) => Err(CliError::bad_argument(format!(
            "error: unexpected argument '{extra}' after `exercise list`"
        ))),
        (n, file) => {
            let exercise = number(n)?;
            let file = file
                .as_ref()
                .map_or_else(|| args.dir.join(exercise.file_name()), Into::into);
            Ok(Action::Window(exercise, file))
        }
    }
}

/// `phong-lab exercise`; the window gets `extend`'s plugins too.
pub fn run(args: &ExerciseArgs, extend: &dyn Fn(&mut App)) -> Result<(), CliError> {
    let mut texts = Texts::default();
    texts.set_lang(lang_or_locale(args.lang));
    match action(args)? {
        Action::List => {
            print!("{}", list(args, &texts));
            Ok(())
        }
        Action::Start(exercise) => {
            print!("{}", start(exercise, args, &texts)?);
            Ok(())
        }
        Action::Window(exercise, file) => {
            if !file.is_file() {
                return Err(CliError::bad_argument(format!(
                    "error: {}: no such file; `phong-lab exercise start {}` writes it",
                    file.display(),
                    exercise.number
                )));
            }
            super::open_exercise_window(
                exercise,
                file,
                lang_or_locale(args.lang),
                args.hint,
                extend,
            )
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
