//! `phong-lab check FILE…`: the grader. The files (a folder: every `NN-*.wgsl` in it) are read
//! and compiled against the contract first, each mistake one line, before any GPU work; then a
//! worker process (`check --worker`) draws every case of every file with one GPU device, and
//! this process waits for it file by file: a file whose shader does not finish in `--timeout`
//! seconds is that file's failure, the worker is stopped and a new one goes on with the rest.

use std::{
    io::{BufRead, BufReader},
    path::PathBuf,
    process::{Child, Command, Stdio},
    sync::{Arc, Mutex, mpsc},
    time::{Duration, Instant},
};

use bevy::app::App;

use super::{
    CliError,
    args::{CheckArgs, CheckFormat, lang_or_locale},
    check_worker::CheckBench,
    gradescope::{Points, results_json},
};
use crate::{
    exercise::{
        Exercise,
        report::{CaseResult, FileResult, Started, remember_result},
        student_file::read_student_file,
    },
    material::student::StudentStage,
    text::{Texts, fill},
    text_id,
};

/// A file to check, and the exercise it is for.
#[derive(Clone, Debug)]
struct Job {
    path: PathBuf,
    exercise: &'static Exercise,
}

/// The files the arguments name, each with its exercise, or the one line for a bad one.
fn jobs(args: &CheckArgs) -> Result<Vec<Job>, CliError> {
    if !args.exercise_of.is_empty() {
        return Ok(args
            .exercise_of
            .iter()
            .filter_map(|pair| {
                let (number, path) = pair.split_once('=')?;
                let exercise = Exercise::get(number.parse().ok()?)?;
                Some(Job {
                    path: path.into(),
                    exercise,
                })
            })
            .collect());
    }
    let mut files = Vec::new();
    for path in &args.files {
        if path.is_dir() {
            let mut inside: Vec<PathBuf> = std::fs::read_dir(path)
                .map_err(|e| CliError::bad_argument(format!("error: {}: {e}", path.display())))?
                .filter_map(|entry| entry.ok().map(|e| e.path()))
                .filter(|p| p.is_file() && Exercise::of_file(p).is_some())
                .collect();
            // An empty submission is graded (every exercise 0) where Gradescope reads it.
            if inside.is_empty() && args.format != CheckFormat::Gradescope {
                return Err(CliError::bad_argument(format!(
                    "error: {}: no exercise files in it (NN-name.wgsl, like 04-distance.wgsl)",
                    path.display()
                )));
            }
            inside.sort();
            files.extend(inside);
        } else {
            files.push(path.clone());
        }
    }
    files
        .into_iter()
        .map(|path| {
            let exercise = match args.exercise {
                Some(number) => Exercise::get(number),
                None => Exercise::of_file(&path),
            };
            let exercise = exercise.ok_or_else(|| {
                CliError::bad_argument(format!(
                    "error: {}: which exercise is it? name it NN-name.wgsl (04-distance.wgsl) or give --exercise N",
                    path.display()
                ))
            })?;
            Ok(Job { path, exercise })
        })
        .collect()
}

/// The stage a file is drawn in: the exercise's, except that exercise 5 written per pixel
/// (`shade`) is drawn so and diagnosed as such.
fn stage_of(job: &Job) -> Result<StudentStage, String> {
    match read_student_file(&job.path, job.exercise.stage) {
        Ok(_) => Ok(job.exercise.stage),
        Err(error) if job.exercise.stage == StudentStage::Vertex => {
            read_student_file(&job.path, StudentStage::Fragment)
                .map(|_| StudentStage::Fragment)
                .map_err(|_| error)
        }
        Err(error) => Err(error),
    }
}

/// `phong-lab check`: 0 when every file passes, 1 when one fails (or times out), 2 for a bad
/// argument or a file that does not compile (or that the GPU refuses), 3 without a GPU.
pub fn run(args: &CheckArgs, extend: &dyn Fn(&mut App)) -> Result<(), CliError> {
    let jobs = jobs(args)?;
    let mut texts = Texts::default();
    texts.set_lang(lang_or_locale(args.lang));
    if args.worker {
        work(&jobs, args, extend, &texts);
        return Ok(());
    }
    if args.format == CheckFormat::Gradescope {
        return gradescope(jobs, args, &texts);
    }
    let as_json = args.json || args.format == CheckFormat::Json;
    let (ready, refusals) = split_refused(jobs);
    for refusal in &refusals {
        print_result(refusal, as_json, &texts);
    }
    let mut refused = refusals.len();
    let mut results = Vec::new();
    if !ready.is_empty() {
        crate::app::check_gpu().map_err(CliError::no_gpu)?;
        // Each file's result as soon as it is known: a class's grading shows as it goes.
        results = supervise(&ready, args, &mut |result| {
            print_result(result, as_json, &texts);
        })?;
    }
    for result in &results {
        remember_result(result);
    }
    refused += results.iter().filter(|r| r.error.is_some()).count();
    let failed = results.iter().any(|r| !r.pass);
    match (refused, failed) {
        (0, false) => Ok(()),
        (0, true) => Err(CliError::failed("")),
        _ => Err(CliError::bad_argument("")),
    }
}

/// `--format gradescope`: every file graded (one that does not compile, or a machine without
/// a GPU, is a score of 0 with its line), then `results.json` on stdout, exit status 0.
fn gradescope(jobs: Vec<Job>, args: &CheckArgs, texts: &Texts) -> Result<(), CliError> {
    let points = match &args.points {
        Some(spec) => Points::parse(spec).map_err(CliError::bad_argument)?,
        None => Points::default(),
    };
    let started = Instant::now();
    let jobs: Vec<Job> = jobs
        .into_iter()
        .filter(|job| points.0.contains_key(&job.exercise.number))
        .collect();
    let (ready, mut results) = split_refused(jobs);
    match crate::app::check_gpu() {
        Ok(_) if !ready.is_empty() => results.extend(supervise(&ready, args, &mut |_| {})?),
        Ok(_) => {}
        Err(line) => results.extend(ready.iter().map(|job| job_error(job, line.clone()))),
    }
    let seconds = started.elapsed().as_secs_f64();
    let verdict = |result: &FileResult| result_text(result, texts);
    let json = results_json(&results, &points, seconds, texts, &verdict);
    println!("{json}");
    Ok(())
}

/// The jobs whose file compiles for its stage, and the results of those that do not (their
/// line), before any GPU work.
fn split_refused(jobs: Vec<Job>) -> (Vec<Job>, Vec<FileResult>) {
    let mut ready = Vec::new();
    let mut refused = Vec::new();
    for job in jobs {
        match stage_of(&job) {
            Ok(_) => ready.push(job),
            Err(line) => refused.push(job_error(&job, line)),
        }
    }
    (ready, refused)
}

fn job_error(job: &Job, line: String) -> FileResult {
    FileResult::error(&job.path.display().to_string(), job.exercise.number, line)
}

/// The worker: every job in this process, a [`Started`] line and a result line each on
/// stdout. After a file the GPU refused it stops: a failed pipeline stays failed in this GPU
/// app, and the parent goes on with the next file in a new worker.
fn work(jobs: &[Job], args: &CheckArgs, extend: &dyn Fn(&mut App), texts: &Texts) {
    let mut bench = CheckBench::new(extend);
    bench.set_hint(args.hint);
    let view: Option<serde_json::Value> = args
        .view
        .as_deref()
        .and_then(|text| serde_json::from_str(text).ok());
    for job in jobs {
        let window_view = view
            .as_ref()
            .and_then(|v| crate::exercise::cases::Case::from_view(job.exercise, v));
        let name = job.path.display().to_string();
        let file = stage_of(job)
            .and_then(|stage| read_student_file(&job.path, stage).map(|file| (file, stage)));
        let out = match &args.out {
            Some(out) if args.out_each_path => Some(path_folder(out, &job.path)),
            out => out.clone(),
        };
        let result = match file {
            Ok((file, stage)) => bench.check(
                job.exercise,
                &file,
                stage,
                out.as_deref(),
                texts,
                window_view.as_ref(),
            ),
            Err(line) => FileResult::error(&name, job.exercise.number, line),
        };
        println!("{}", result.to_line());
        if result.error.is_some() {
            return;
        }
    }
}

/// `out`'s folder for the file at `path` with `--out-each-path`: named by a hash of its path,
/// the file's own folder (its stem) inside.
pub(super) fn path_folder(out: &std::path::Path, path: &std::path::Path) -> PathBuf {
    use std::hash::{DefaultHasher, Hash, Hasher};
    let mut hasher = DefaultHasher::new();
    path.hash(&mut hasher);
    out.join(format!("{:016x}", hasher.finish()))
}

/// The results of the files of `paths` (each with its exercise), checked as `check` does: a
/// file that does not compile is its error line, the rest go through the worker; `each`
/// sees every result as it comes. No GPU is one line (exit status 3).
pub(super) fn grade(
    paths: Vec<(PathBuf, &'static Exercise)>,
    args: &CheckArgs,
    each: &mut dyn FnMut(&FileResult),
) -> Result<Vec<FileResult>, CliError> {
    let jobs = paths
        .into_iter()
        .map(|(path, exercise)| Job { path, exercise });
    let (ready, mut results) = split_refused(jobs.collect());
    results.iter().for_each(&mut *each);
    if !ready.is_empty() {
        crate::app::check_gpu().map_err(CliError::no_gpu)?;
        results.extend(supervise(&ready, args, each)?);
    }
    Ok(results)
}

/// How long a worker may take to start (a cold GPU app) before its first file's clock starts.
const START_UP: Duration = Duration::from_secs(120);

/// What a worker sends: a line of its stdout, or its end.
enum WorkerLine {
    Started,
    Result(Box<FileResult>),
    Other(String),
}

/// A worker process: its lines as they come, and the last lines of its stderr.
struct Worker {
    child: Child,
    lines: mpsc::Receiver<WorkerLine>,
    log: Arc<Mutex<Vec<String>>>,
}

/// Starts a worker for `jobs` and a thread that hands on its stdout, line by line; its stderr
/// (Bevy's log, on a driver's failure) is kept, the last lines of it, for the parent's message.
fn start_worker(jobs: &[Job], args: &CheckArgs) -> Result<Worker, CliError> {
    let exe = std::env::current_exe()
        .map_err(|e| CliError::failed(format!("error: cannot start the grader: {e}")))?;
    let mut command = Command::new(&exe);
    command.arg("check").arg("--worker");
    if let Some(out) = &args.out {
        command.arg("--out").arg(out);
    }
    if args.out_each_path {
        command.arg("--out-each-path");
    }
    let hint = clap::ValueEnum::to_possible_value(&args.hint).expect("every hint is named");
    command.arg("--hint").arg(hint.get_name());
    if let Some(lang) = args.lang {
        command.arg("--lang").arg(crate::text::value_name(lang));
    }
    if let Some(view) = &args.view {
        command.arg("--view").arg(view);
    }
    for job in jobs {
        command
            .arg("--exercise-of")
            .arg(format!("{}={}", job.exercise.number, job.path.display()));
    }
    let mut child = command
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .stdin(Stdio::null())
        .spawn()
        .map_err(|e| CliError::failed(format!("error: cannot start the grader: {e}")))?;
    let stdout = child.stdout.take().expect("piped");
    let stderr = child.stderr.take().expect("piped");
    let (send, receive) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines() {
            let Ok(line) = line else { break };
            let parsed = if serde_json::from_str::<Started>(&line).is_ok() {
                WorkerLine::Started
            } else {
                match serde_json::from_str::<FileResult>(&line) {
                    Ok(result) => WorkerLine::Result(Box::new(result)),
                    Err(_) => WorkerLine::Other(line),
                }
            };
            if send.send(parsed).is_err() {
                break;
            }
        }
    });
    let log = Arc::new(Mutex::new(Vec::new()));
    let kept = log.clone();
    std::thread::spawn(move || {
        for line in BufReader::new(stderr).lines() {
            let Ok(line) = line else { break };
            if let Ok(mut kept) = kept.lock() {
                kept.push(line);
                let excess = kept.len().saturating_sub(5);
                kept.drain(..excess);
            }
        }
    });
    Ok(Worker {
        child,
        lines: receive,
        log,
    })
}

/// Runs the worker over `jobs`, a file at a time within the time limit (counted from the
/// file's own start), starting a new worker after one that stopped or had to be stopped;
/// `each` sees every result as it comes.
fn supervise(
    jobs: &[Job],
    args: &CheckArgs,
    each: &mut dyn FnMut(&FileResult),
) -> Result<Vec<FileResult>, CliError> {
    let limit = Duration::from_secs(args.timeout);
    let mut results = Vec::new();
    let mut next = 0;
    while next < jobs.len() {
        let Worker {
            mut child,
            lines: receive,
            log,
        } = start_worker(&jobs[next..], args)?;
        let first = next;
        let mut deadline = Instant::now() + START_UP + limit;
        let mut started = false;
        while next < jobs.len() {
            let job = &jobs[next];
            let name = job.path.display().to_string();
            let number = job.exercise.number;
            let wait = deadline.saturating_duration_since(Instant::now());
            let (result, go_on) = match receive.recv_timeout(wait) {
                Ok(WorkerLine::Started) => {
                    started = true;
                    deadline = Instant::now() + limit;
                    continue;
                }
                Ok(WorkerLine::Result(result)) => (Some(*result), true),
                Ok(WorkerLine::Other(line)) => (Some(FileResult::error(&name, number, line)), true),
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    let _ = child.kill();
                    let _ = child.wait();
                    let result = if started {
                        FileResult::timed_out(&name, number, args.timeout)
                    } else {
                        FileResult::error(&name, number, "error: the grader did not start".into())
                    };
                    (Some(result), false)
                }
                // The worker stopped (after a file the GPU refused, or crashing): a new one
                // goes on, unless this one gave nothing at all.
                Err(mpsc::RecvTimeoutError::Disconnected) => {
                    let last = log.lock().ok().and_then(|l| l.last().cloned());
                    let line = match last {
                        Some(last) => {
                            format!("error: {name}: the grader stopped on this file: {last}")
                        }
                        None => format!("error: {name}: the grader stopped on this file"),
                    };
                    let result = (next == first).then(|| FileResult::error(&name, number, line));
                    (result, false)
                }
            };
            if let Some(result) = result {
                each(&result);
                results.push(result);
                next += 1;
                started = false;
                deadline = Instant::now() + START_UP + limit;
            }
            if !go_on {
                break;
            }
        }
        let _ = child.kill();
        let _ = child.wait();
    }
    Ok(results)
}

/// The table, the verdict and the diagnosis of one file (or its JSON line); a file that could
/// not be checked is its one line on stderr.
fn print_result(result: &FileResult, as_json: bool, texts: &Texts) {
    if let Some(error) = &result.error {
        eprintln!("{error}");
    }
    if as_json {
        println!("{}", result.to_line());
    } else if result.error.is_none() {
        println!("{}", result_text(result, texts));
    }
}

/// What `check` says of one file, in the interface language: the cases' table, the verdict
/// and the diagnosis; a time-out's line, or the line of a file that could not be checked.
fn result_text(result: &FileResult, texts: &Texts) -> String {
    let file = result.file.as_str();
    if result.timed_out {
        let limit = result.timeout_s.unwrap_or_default();
        return texts.fill(text_id!("check.timed_out"), &[&file, &limit]);
    }
    if let Some(error) = &result.error {
        return error.clone();
    }
    let t = |id| texts.get(id);
    let mut out = format!(
        "| {} |\n| --- | ---: | ---: | --- |\n",
        CaseResult::headings(texts).join(" | ")
    );
    for case in &result.cases {
        out += &format!("| {} |\n", case.cells(texts).join(" | "));
    }
    let (passed, exercise) = (result.passed_cases, result.exercise);
    if result.pass {
        out += &fill(t(text_id!("check.passed")), &[&file, &exercise, &passed]);
        out.push('\n');
    } else {
        let cases = result.cases.len();
        out += &fill(
            t(text_id!("check.failed")),
            &[&file, &exercise, &passed, &cases],
        );
        out.push('\n');
        if let Some(diagnosis) = &result.diagnosis {
            out += &format!("→ {}\n", diagnosis.message);
        }
    }
    out
}
