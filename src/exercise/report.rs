//! The grader's result for one file, as `check --json` prints it (one line a file) and as the
//! exercise window and a course's autograder read it back: one typed value, written and read
//! with serde.

use serde::{Deserialize, Serialize};

use super::{
    diagnosis::{Diagnosis, TermStatus},
    probe::Property,
    repair::Repair,
};
use crate::{text::Texts, text_id};

/// One case's comparison.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CaseResult {
    /// The case's name.
    pub case: String,
    /// The share of the object's pixels within 2/255.
    pub within: f64,
    /// The largest difference of a channel, in 1/255 steps.
    pub worst: u8,
    /// How many pixels the object covers.
    #[serde(default)]
    pub covered: u64,
    /// Whether the case is within the parity bar.
    pub pass: bool,
}

impl CaseResult {
    /// The cases' table's headings, in `texts`' language: case, within 2/255, worst, pass.
    pub fn headings(texts: &Texts) -> [String; 4] {
        [
            text_id!("check.case"),
            text_id!("check.within"),
            text_id!("check.worst"),
            text_id!("check.pass"),
        ]
        .map(|id| texts.get(id).to_string())
    }

    /// This case's row of the table, under [`CaseResult::headings`].
    pub fn cells(&self, texts: &Texts) -> [String; 4] {
        let pass = if self.pass {
            text_id!("check.yes")
        } else {
            text_id!("check.no")
        };
        [
            self.case.clone(),
            format!("{:.1} %", self.within * 100.0),
            format!("{}/255", self.worst),
            texts.get(pass).to_string(),
        ]
    }
}

/// One file's result.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FileResult {
    /// The file, as it was named.
    pub file: String,
    /// Its exercise (1 to 7).
    pub exercise: u32,
    /// Every case passed.
    pub pass: bool,
    /// The one line for a file that could not be checked (it does not compile, or the GPU
    /// refused it): exit status 2.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// The shader did not finish within `--timeout`.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub timed_out: bool,
    /// The time limit, with `timed_out`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub timeout_s: Option<u64>,
    /// How many cases passed.
    #[serde(default)]
    pub passed_cases: usize,
    /// Each case.
    #[serde(default)]
    pub cases: Vec<CaseResult>,
    /// The exercise window's view at the save, graded apart from the cases.
    #[serde(default)]
    pub view: Option<CaseResult>,
    /// What is wrong, for a file that fails.
    #[serde(default)]
    pub diagnosis: Option<Diagnosis>,
    /// The verified repair the diagnosis names (labs.md §13), as much of it as `--hint` tells;
    /// `null` when none is named.
    #[serde(default)]
    pub repair: Option<Repair>,
    /// The properties of the formula the probes measured, the most basic first.
    #[serde(default)]
    pub properties: Vec<Property>,
    /// Each part of the formula: right, wrong, missing or not asked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub terms: Option<TermStatus>,
}

impl FileResult {
    /// A file that could not be checked: `line` says why.
    pub fn error(file: &str, exercise: u32, line: String) -> Self {
        Self {
            file: file.into(),
            exercise,
            error: Some(line),
            ..Self::default()
        }
    }

    /// A file whose shader did not finish within `timeout_s`.
    pub fn timed_out(file: &str, exercise: u32, timeout_s: u64) -> Self {
        Self {
            file: file.into(),
            exercise,
            timed_out: true,
            timeout_s: Some(timeout_s),
            ..Self::default()
        }
    }

    /// The JSON line.
    pub fn to_line(&self) -> String {
        serde_json::to_string(self).expect("a result is plain data")
    }
}

/// The worker's line before it starts a file: the parent's clock for `--timeout` starts here,
/// so the worker's own start-up is not counted against the first file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Started {
    /// The file the worker starts on.
    pub started: String,
}

/// Where `exercise list` finds each file's last result: `.phong-lab-check.json` in its folder.
pub fn results_file(folder: &std::path::Path) -> std::path::PathBuf {
    folder.join(".phong-lab-check.json")
}

/// Records `result` beside its file (for `exercise list`), by file name: passed or not.
pub fn remember_result(result: &FileResult) {
    use serde_json::{Map, Value, json};
    let path = std::path::Path::new(&result.file);
    let folder = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    let record = results_file(folder);
    let mut all: Map<String, Value> = std::fs::read_to_string(&record)
        .ok()
        .and_then(|text| serde_json::from_str(&text).ok())
        .unwrap_or_default();
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_default();
    all.insert(name, json!({"pass": result.pass}));
    let _ = std::fs::write(&record, Value::Object(all).to_string() + "\n");
}
