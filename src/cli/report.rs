//! `phong-lab report SUBMISSIONS`: a class graded in one `check` run (or read back from an
//! earlier run's `--from grades.jsonl`) and written as a folder to open in a browser: the
//! pages ([`crate::exercise::class::html`]), `grades.csv`, `findings.csv`, `grades.jsonl` and
//! the pictures of each failing file's worst case. It is written to a folder beside `--out`
//! and renamed into place, so that a report is never half-written.

use std::{
    collections::BTreeMap,
    io::{IsTerminal, Write},
    path::{Path, PathBuf},
    time::Instant,
};

use super::{
    CliError,
    args::{CheckArgs, CheckFormat, ReportArgs, lang_or_locale},
    check::{grade, path_folder},
    gradescope::Points,
};
use crate::{
    exercise::{
        EXERCISES, Exercise,
        class::{Class, Submission, csv, html, same_after_renaming, submissions},
        repair::Hint,
        report::FileResult,
    },
    text::Texts,
    text_id,
};

/// The side of a picture in the report, in pixels.
const THUMBNAIL: u32 = 96;

/// `phong-lab report`: 0 once the report is written (whatever the class's results), 2 for a
/// bad argument, 3 without a GPU.
pub fn run(args: &ReportArgs) -> Result<(), CliError> {
    let mut texts = Texts::default();
    texts.set_lang(lang_or_locale(args.lang));
    let points = match &args.points {
        Some(spec) => Points::parse(spec).map_err(CliError::bad_argument)?,
        None => Points::default(),
    };
    let class_folder = &args.submissions;
    let found = submissions(class_folder).map_err(CliError::bad_argument)?;
    let staging = staging_folder(&args.out)?;
    let results = match &args.from {
        Some(from) => read_results(from),
        None => grade_class(&found, &points, args, &staging, &texts),
    };
    // Nothing is left behind by a run that ends here (a bad line, no GPU).
    let results = results.inspect_err(|_| {
        let _ = std::fs::remove_dir_all(&staging);
    })?;
    let title = (class_folder.canonicalize().ok())
        .and_then(|p| p.file_name().map(|n| n.to_string_lossy().to_string()))
        .unwrap_or_else(|| class_folder.display().to_string());
    let by_path: BTreeMap<PathBuf, FileResult> = (results.iter())
        .map(|r| (PathBuf::from(&r.file), r.clone()))
        .collect();
    let class = Class::new(title, &found, &by_path, points.0);
    let written = write_report(&class, &found, &results, &staging, &texts);
    let written = written.and_then(|()| {
        let _ = std::fs::remove_dir_all(staging.join("cases"));
        replace(&staging, &args.out)
    });
    written.map_err(|e| {
        let _ = std::fs::remove_dir_all(&staging);
        CliError::failed(format!("error: {}: {e}", args.out.display()))
    })
}

/// A new folder beside `out` to write the report in; `out` itself, if it exists, must be an
/// earlier report (its `index.html`) or empty, so that nothing else is replaced.
fn staging_folder(out: &Path) -> Result<PathBuf, CliError> {
    let shown = out.display();
    if out.exists() {
        let empty = std::fs::read_dir(out).is_ok_and(|mut d| d.next().is_none());
        if !out.is_dir() || !(empty || out.join("index.html").is_file()) {
            return Err(CliError::bad_argument(format!(
                "error: {shown}: it exists and is not a report; name another --out"
            )));
        }
    }
    let name = out
        .file_name()
        .map_or("report".into(), |n| n.to_string_lossy().to_string());
    let parent = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let staging = parent.join(format!(".{name}.writing-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&staging);
    std::fs::create_dir_all(staging.join("students"))
        .and_then(|()| std::fs::create_dir_all(staging.join("thumbs")))
        .map_err(|e| CliError::bad_argument(format!("error: {shown}: {e}")))?;
    Ok(staging)
}

/// `staging` renamed to `out`, an earlier report there taken away first.
fn replace(staging: &Path, out: &Path) -> std::io::Result<()> {
    if out.exists() {
        std::fs::remove_dir_all(out)?;
    }
    std::fs::rename(staging, out)
}

/// The `check --json` lines of `path`, or the one line naming the first bad one.
fn read_results(path: &Path) -> Result<Vec<FileResult>, CliError> {
    let shown = path.display();
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::bad_argument(format!("error: {shown}: {e}")))?;
    let lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    lines
        .map(|(i, line)| {
            serde_json::from_str(line).map_err(|e| {
                CliError::bad_argument(format!(
                    "error: {shown}:{}: not a line of check --json: {e}",
                    i + 1
                ))
            })
        })
        .collect()
}

/// Every file of the class graded in one run, its pictures under `staging/cases/`, with a
/// progress bar on stderr.
fn grade_class(
    class: &[Submission],
    points: &Points,
    args: &ReportArgs,
    staging: &Path,
    texts: &Texts,
) -> Result<Vec<FileResult>, CliError> {
    let mut paths = Vec::new();
    for submission in class {
        for number in points.0.keys() {
            let exercise = Exercise::get(*number).expect("points name exercises 1…7");
            if let Some(file) = submission.file(*number) {
                paths.push((file.clone(), exercise));
            }
        }
    }
    let check = CheckArgs {
        files: Vec::new(),
        exercise: None,
        out: Some(staging.join("cases")),
        json: true,
        format: CheckFormat::Json,
        points: None,
        lang: args.lang,
        hint: Hint::Line,
        timeout: args.timeout,
        worker: false,
        exercise_of: Vec::new(),
        view: None,
        out_each_path: true,
    };
    let mut progress = Progress::new(paths.len(), texts);
    let results = grade(paths, &check, &mut |_| progress.step());
    progress.finish();
    results
}

/// Files done / total and the time left, on stderr: a bar redrawn in place on a terminal, a
/// line at each tenth otherwise.
struct Progress<'t> {
    total: usize,
    done: usize,
    started: Instant,
    terminal: bool,
    texts: &'t Texts,
}

impl<'t> Progress<'t> {
    fn new(total: usize, texts: &'t Texts) -> Self {
        Self {
            total,
            done: 0,
            started: Instant::now(),
            terminal: std::io::stderr().is_terminal(),
            texts,
        }
    }

    fn step(&mut self) {
        self.done += 1;
        let tenth = (self.total / 10).max(1);
        if !self.terminal && !self.done.is_multiple_of(tenth) && self.done != self.total {
            return;
        }
        let each = self.started.elapsed().as_secs_f64() / self.done as f64;
        let left = each * (self.total - self.done) as f64;
        let left = if left >= 90.0 {
            format!("{:.0} min", left / 60.0)
        } else {
            format!("{left:.0} s")
        };
        let line = self.texts.fill(
            text_id!("report.progress"),
            &[&self.done, &self.total, &left],
        );
        let mut stderr = std::io::stderr();
        if self.terminal {
            let filled = 30 * self.done / self.total.max(1);
            let bar = "#".repeat(filled) + &".".repeat(30 - filled);
            let _ = write!(stderr, "\r[{bar}] {line}   ");
        } else {
            let _ = writeln!(stderr, "{line}");
        }
    }

    fn finish(&self) {
        if self.terminal && self.total > 0 {
            let _ = writeln!(std::io::stderr());
        }
    }
}

/// The report's files in `staging`.
fn write_report(
    class: &Class,
    found: &[Submission],
    results: &[FileResult],
    staging: &Path,
    texts: &Texts,
) -> std::io::Result<()> {
    let mut pictured = BTreeMap::new();
    for (row, student) in class.students.iter().enumerate() {
        for (number, cell) in &student.cells {
            let (Some(file), Some(result)) = (&cell.file, &cell.result) else {
                continue;
            };
            let stem = staging
                .join("thumbs")
                .join(format!("{}-{number}", student.slug));
            if !result.pass && thumbnails(staging, file, result, &stem) {
                pictured.insert((row, *number), ());
            }
        }
    }
    let shown = |row: usize, number: u32| pictured.contains_key(&(row, number));
    let same = same_files(class, found);
    std::fs::write(
        staging.join("index.html"),
        html::index(class, &same, texts, &shown),
    )?;
    for row in 0..class.students.len() {
        let page = html::student_page(class, row, texts, &shown);
        let name = format!("{}.html", class.students[row].slug);
        std::fs::write(staging.join("students").join(name), page)?;
    }
    let fonts = staging.join("fonts");
    std::fs::create_dir_all(&fonts)?;
    std::fs::write(fonts.join(html::FONT_FILE), crate::ui::fonts::HANGUL_FONT)?;
    let licence = include_str!("../../assets/fonts/OFL.txt");
    std::fs::write(fonts.join("OFL.txt"), licence)?;
    std::fs::write(staging.join("grades.csv"), csv::grades(class))?;
    std::fs::write(staging.join("findings.csv"), csv::findings(class))?;
    let lines: Vec<String> = results.iter().map(FileResult::to_line).collect();
    std::fs::write(staging.join("grades.jsonl"), lines.join("\n") + "\n")
}

/// The pictures of `result`'s worst case (the failing case with the fewest pixels within
/// 2/255), made small as `stem-{yours,expected,difference}.png`; whether there were any.
fn thumbnails(staging: &Path, file: &Path, result: &FileResult, stem: &Path) -> bool {
    let failing = result.cases.iter().enumerate().filter(|(_, c)| !c.pass);
    let Some((index, _)) = failing.min_by(|a, b| a.1.within.total_cmp(&b.1.within)) else {
        return false;
    };
    let Some(own) = file.file_stem() else {
        return false;
    };
    let folder = path_folder(&staging.join("cases"), file).join(own);
    let number = index + 1;
    let kinds = ["yours", "expected", "difference"];
    kinds.iter().all(|kind| {
        let from = folder.join(format!("case-{number}-{kind}.png"));
        let Ok(image) = image::open(&from) else {
            return false;
        };
        // Nearest neighbour: every pixel kept is one the grader drew.
        let small = image.resize(THUMBNAIL, THUMBNAIL, image::imageops::FilterType::Nearest);
        let to = PathBuf::from(format!("{}-{kind}.png", stem.display()));
        small.save(to).is_ok()
    })
}

/// Per exercise, the rows of the students whose files are the same once renamed.
fn same_files(class: &Class, found: &[Submission]) -> Vec<(u32, Vec<usize>)> {
    let mut out = Vec::new();
    for number in &class.exercises {
        let files: Vec<(usize, String)> = (found.iter().enumerate())
            .filter_map(|(row, s)| Some((row, std::fs::read_to_string(s.file(*number)?).ok()?)))
            .collect();
        let starter = EXERCISES
            .iter()
            .find(|e| e.number == *number)
            .map(|e| e.starter);
        let left_out: Vec<&str> = starter.into_iter().collect();
        for group in same_after_renaming(&files, &left_out) {
            out.push((*number, group));
        }
    }
    out
}
