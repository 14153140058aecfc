//! `check --format gradescope`: the results as Gradescope's autograder reads them
//! (`/autograder/results/results.json`): `score`, `execution_time`, `output`, and one test per
//! exercise with `name`, `score`, `max_score`, `status`, `output` and `visibility`. An exercise
//! of the points table with no file in the submission is a test with score 0 that says so; a
//! file that does not compile or times out is a test with score 0 and its message.

use std::collections::BTreeMap;

use serde_json::{Value, json};

use crate::{
    exercise::{EXERCISES, Exercise, report::FileResult},
    text::Texts,
    text_id,
};

/// Points per exercise: `N=POINTS`, comma-separated or one a line (`#` starts a comment); the
/// exercises it names are the ones graded. `None`: every exercise, one point each.
#[derive(Clone, Debug, PartialEq)]
pub struct Points(pub BTreeMap<u32, f64>);

impl Default for Points {
    fn default() -> Self {
        Self(EXERCISES.iter().map(|e| (e.number, 1.0)).collect())
    }
}

impl Points {
    /// `--points`: a file of `N=POINTS` lines, or the same inline (`1=10,4=20`).
    pub fn parse(spec: &str) -> Result<Self, String> {
        let text = match std::fs::read_to_string(spec) {
            Ok(text) => text,
            Err(_) if spec.contains('=') => spec.replace(',', "\n"),
            Err(e) => return Err(format!("error: invalid value for '--points': {spec}: {e}")),
        };
        let mut points = BTreeMap::new();
        for line in text.lines() {
            let line = line.split('#').next().unwrap_or_default().trim();
            if line.is_empty() {
                continue;
            }
            let bad = || {
                format!(
                    "error: invalid value for '--points': `{line}`: write N=POINTS, an exercise \
                     1…7 and its points (4=20)"
                )
            };
            let (number, value) = line.split_once('=').ok_or_else(bad)?;
            let number: u32 = number.trim().parse().map_err(|_| bad())?;
            let value: f64 = value.trim().parse().map_err(|_| bad())?;
            if Exercise::get(number).is_none() || !value.is_finite() || value < 0.0 {
                return Err(bad());
            }
            points.insert(number, value);
        }
        if points.is_empty() {
            return Err(format!(
                "error: invalid value for '--points': {spec}: no exercise in it"
            ));
        }
        Ok(Self(points))
    }
}

/// What the verdict of one file says, for its test's `output`.
pub type Verdict<'a> = &'a dyn Fn(&FileResult) -> String;

/// `results.json` for `results` (a file each, in the order checked), graded by `points`, with
/// `seconds` the run took; `verdict` words each file's output in the interface language.
pub fn results_json(
    results: &[FileResult],
    points: &Points,
    seconds: f64,
    texts: &Texts,
    verdict: Verdict,
) -> Value {
    let mut tests = Vec::new();
    let mut score = 0.0;
    for (&number, &max_score) in &points.0 {
        let exercise = Exercise::get(number).expect("Points holds exercises 1…7");
        let name = format!("{}. {}", number, texts.get(exercise.title));
        // The first file for the exercise; a second one would be a second submission of it.
        let test = match results.iter().find(|r| r.exercise == number) {
            Some(result) => {
                let got = if result.pass { max_score } else { 0.0 };
                score += got;
                json!({
                    "name": format!("{name} ({})", file_name(&result.file)),
                    "score": got,
                    "max_score": max_score,
                    "status": if result.pass { "passed" } else { "failed" },
                    "output": verdict(result),
                    "visibility": "visible",
                })
            }
            None => json!({
                "name": name,
                "score": 0.0,
                "max_score": max_score,
                "status": "failed",
                "output": texts.fill(text_id!("gradescope.missing"), &[&exercise.file_name()]),
                "visibility": "visible",
            }),
        };
        tests.push(test);
    }
    let passed = tests.iter().filter(|t| t["status"] == "passed").count();
    json!({
        "score": score,
        "execution_time": seconds.ceil() as u64,
        "output": texts.fill(text_id!("gradescope.summary"), &[&passed, &tests.len()]),
        "tests": tests,
    })
}

fn file_name(path: &str) -> String {
    std::path::Path::new(path)
        .file_name()
        .map_or(path.to_string(), |n| n.to_string_lossy().into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_are_read_inline_or_from_a_file_and_bad_ones_say_how_to_write_them() {
        assert_eq!(
            Points::parse("1=10,4=20").unwrap().0,
            BTreeMap::from([(1, 10.0), (4, 20.0)])
        );
        let file = std::env::temp_dir().join(format!("points-{}.txt", std::process::id()));
        std::fs::write(&file, "# lab 20\n4 = 2.5\n5=1 # Gouraud\n").unwrap();
        let parsed = Points::parse(&file.display().to_string()).unwrap();
        assert_eq!(parsed.0, BTreeMap::from([(4, 2.5), (5, 1.0)]));
        let _ = std::fs::remove_file(&file);
        for bad in ["8=1", "4=-1", "4", "x=1", "4=ten"] {
            let error = Points::parse(bad).unwrap_err();
            assert!(
                error.starts_with("error: invalid value for '--points'"),
                "{error}"
            );
            assert_eq!(error.lines().count(), 1);
        }
    }

    #[test]
    fn a_failing_or_missing_exercise_scores_0_and_the_score_is_the_sum() {
        let texts = Texts::default();
        let pass = FileResult {
            file: "sub/01-ambient.wgsl".into(),
            exercise: 1,
            pass: true,
            ..FileResult::default()
        };
        let broken = FileResult::error(
            "sub/02-diffuse.wgsl",
            2,
            "sub/02-diffuse.wgsl:3:1: x".into(),
        );
        let points = Points::parse("1=10,2=10,3=5").unwrap();
        let results = results_json(&[pass, broken], &points, 2.2, &texts, &|r| {
            r.error.clone().unwrap_or_else(|| "ok".into())
        });
        let tests = results["tests"].as_array().unwrap();
        assert_eq!(tests.len(), 3);
        let scores: Vec<f64> = tests.iter().map(|t| t["score"].as_f64().unwrap()).collect();
        assert_eq!(scores, [10.0, 0.0, 0.0]);
        assert_eq!(results["score"], 10.0);
        assert_eq!(results["execution_time"], 3);
        assert_eq!(tests[1]["output"], "sub/02-diffuse.wgsl:3:1: x");
        assert!(
            tests[2]["output"]
                .as_str()
                .unwrap()
                .contains("03-specular.wgsl")
        );
        for test in tests {
            for (field, kind) in [
                ("name", "string"),
                ("status", "string"),
                ("output", "string"),
            ] {
                assert!(test[field].is_string(), "{field} is a {kind}: {test}");
            }
            assert!(test["max_score"].is_number() && test["visibility"] == "visible");
        }
    }
}
