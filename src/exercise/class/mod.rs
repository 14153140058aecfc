//! A class's results put together, for the instructor's question "what did my class get
//! wrong?": the students found in a folder of submissions (Gradescope's export, a GitHub
//! Classroom clone, or one folder a student), each student's outcome per exercise, the
//! findings ranked by how many students got each, and files that are the same once names,
//! comments and spaces are taken away. [`html`] writes it as pages, [`csv`] as tables.

pub mod csv;
pub mod html;
mod same;
mod submissions;
mod svg;

use std::{collections::BTreeMap, path::PathBuf};

pub use same::same_after_renaming;
pub use submissions::{Submission, SubmissionNote, submissions};

use super::report::FileResult;

/// How one student's file for one exercise came out.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// Every case passed.
    Pass,
    /// It failed: the finding's id ([`finding_id`]).
    Fail(String),
    /// It could not be checked (it does not compile, the GPU refused it): the line.
    Error(String),
    /// The shader did not finish in time.
    TimedOut,
    /// The student handed in no file for the exercise.
    Missing,
}

impl Outcome {
    /// Its name in `grades.csv` and the page's classes: `pass`, `fail`, `error`,
    /// `timed_out`, `missing`.
    pub fn name(&self) -> &'static str {
        match self {
            Outcome::Pass => "pass",
            Outcome::Fail(_) => "fail",
            Outcome::Error(_) => "error",
            Outcome::TimedOut => "timed_out",
            Outcome::Missing => "missing",
        }
    }

    /// The finding a class's table counts it under (empty for a pass).
    pub fn finding(&self) -> &str {
        match self {
            Outcome::Pass => "",
            Outcome::Fail(id) => id,
            Outcome::Error(_) => "error",
            Outcome::TimedOut => "timed_out",
            Outcome::Missing => "missing",
        }
    }
}

/// The finding a failing file is counted under: a verified repair as `repair.PART.KIND` (the
/// part of the formula its first edit mends, the kind of edit: `repair.specular.field`), any
/// other diagnosis by its id (`measured.diffuse.distance`, `black`, …).
pub fn finding_id(result: &FileResult) -> String {
    let Some(diagnosis) = &result.diagnosis else {
        return "images".into();
    };
    match (&result.repair, diagnosis.findings.first()) {
        (Some(repair), Some(first)) => {
            let part = first.tags.first().map_or("formula", String::as_str);
            let kind = repair.edits.first().map(|e| e.kind);
            let kind = kind.map(|k| serde_json::to_value(k).unwrap_or_default());
            let kind = kind.as_ref().and_then(|k| k.as_str()).unwrap_or("edit");
            format!("repair.{part}.{kind}")
        }
        _ => diagnosis.id.clone(),
    }
}

/// One exercise of one student.
#[derive(Clone, Debug)]
pub struct Cell {
    /// How it came out.
    pub outcome: Outcome,
    /// The file graded, if any.
    pub file: Option<PathBuf>,
    /// The grader's result, if the file was graded.
    pub result: Option<FileResult>,
}

/// One student's row.
#[derive(Clone, Debug)]
pub struct StudentRow {
    /// The name shown (the submitter's name where the export has one, else the folder's).
    pub name: String,
    /// The page's file name: `students/<slug>.html`.
    pub slug: String,
    /// The student's folder.
    pub folder: PathBuf,
    /// Each exercise graded, by number.
    pub cells: BTreeMap<u32, Cell>,
    /// A problem with the submission itself: an empty folder, one that cannot be read.
    pub note: Option<SubmissionNote>,
}

/// The students who got one finding in one exercise.
#[derive(Clone, Debug, PartialEq)]
pub struct FindingGroup {
    /// The finding's id.
    pub id: String,
    /// The rows (indices into [`Class::students`]) of the students who got it.
    pub students: Vec<usize>,
}

/// A class: its students, each exercise's column.
#[derive(Clone, Debug)]
pub struct Class {
    /// The class's name (its folder's).
    pub title: String,
    /// The exercises graded, in order.
    pub exercises: Vec<u32>,
    /// Points per exercise.
    pub points: BTreeMap<u32, f64>,
    /// Every student, in the order of their names.
    pub students: Vec<StudentRow>,
}

impl Class {
    /// The class of `submissions` with `results` (by file path as graded), grading the
    /// exercises of `points`.
    pub fn new(
        title: String,
        submissions: &[Submission],
        results: &BTreeMap<PathBuf, FileResult>,
        points: BTreeMap<u32, f64>,
    ) -> Self {
        let exercises: Vec<u32> = points.keys().copied().collect();
        let mut slugs = Vec::new();
        let students = submissions
            .iter()
            .map(|submission| {
                let slug = unique_slug(&submission.name, &mut slugs);
                let cells = exercises
                    .iter()
                    .map(|number| (*number, cell(submission.file(*number), results)))
                    .collect();
                let note = submission.note.clone();
                StudentRow {
                    name: submission.name.clone(),
                    slug,
                    folder: submission.folder.clone(),
                    cells,
                    note,
                }
            })
            .collect();
        Self {
            title,
            exercises,
            points,
            students,
        }
    }

    /// Exercise `number`'s findings, the most students first (ties by id), those of files that
    /// were not checked or not handed in last; passes left out.
    pub fn findings(&self, number: u32) -> Vec<FindingGroup> {
        let mut groups: BTreeMap<String, Vec<usize>> = BTreeMap::new();
        for (row, student) in self.students.iter().enumerate() {
            let Some(cell) = student.cells.get(&number) else {
                continue;
            };
            let id = cell.outcome.finding();
            if !id.is_empty() {
                groups.entry(id.to_string()).or_default().push(row);
            }
        }
        let mut out: Vec<FindingGroup> = groups
            .into_iter()
            .map(|(id, students)| FindingGroup { id, students })
            .collect();
        // What was wrong in the files first; files not checked, late or missing after.
        let aside = |g: &FindingGroup| ["error", "timed_out", "missing"].contains(&g.id.as_str());
        out.sort_by(|a, b| {
            let most = b.students.len().cmp(&a.students.len());
            aside(a).cmp(&aside(b)).then(most).then(a.id.cmp(&b.id))
        });
        out
    }

    /// How many students passed exercise `number`.
    pub fn passed(&self, number: u32) -> usize {
        let pass =
            |s: &&StudentRow| s.cells.get(&number).map(|c| &c.outcome) == Some(&Outcome::Pass);
        self.students.iter().filter(pass).count()
    }

    /// How many files were handed in.
    pub fn files(&self) -> usize {
        let cells = self.students.iter().flat_map(|s| s.cells.values());
        cells.filter(|c| c.file.is_some()).count()
    }
}

fn cell(file: Option<&PathBuf>, results: &BTreeMap<PathBuf, FileResult>) -> Cell {
    let Some(file) = file else {
        return Cell {
            outcome: Outcome::Missing,
            file: None,
            result: None,
        };
    };
    let result = results.get(file).cloned();
    let outcome = match &result {
        None => Outcome::Error("not graded".into()),
        Some(r) if r.timed_out => Outcome::TimedOut,
        Some(r) => match &r.error {
            Some(line) => Outcome::Error(line.clone()),
            None if r.pass => Outcome::Pass,
            None => Outcome::Fail(finding_id(r)),
        },
    };
    Cell {
        outcome,
        file: Some(file.clone()),
        result,
    }
}

/// A file name made of `name` (letters and digits kept, Hangul too), unique among `taken`.
fn unique_slug(name: &str, taken: &mut Vec<String>) -> String {
    let base: String = name
        .chars()
        .map(|c| if c.is_alphanumeric() { c } else { '-' })
        .collect();
    let base = base.trim_matches('-');
    let base = if base.is_empty() { "student" } else { base };
    let mut slug = base.to_string();
    let mut n = 2;
    while taken.contains(&slug) {
        slug = format!("{base}-{n}");
        n += 1;
    }
    taken.push(slug.clone());
    slug
}
