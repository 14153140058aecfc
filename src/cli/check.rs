//! `phong-lab check FILE…`: the grader. The files (a folder: every `NN-*.wgsl` in it) are read
//! and compiled against the contract first, each mistake one line, before any GPU work; then a
//! worker process (`check --worker`) draws every case of every file with one GPU device, and
//! this process waits for it file by file: a file whose shader does not finish in `--timeout`
//! seconds is that file's failure, the worker is stopped and a new one goes on with the rest.

use std::{
    io::{BufRead, BufReader},
    path::{Path, PathBuf},
    process::{Command, Stdio},
    sync::mpsc,
    time::Duration,
};

use bevy::app::App;
use serde_json::{Value, json};

use super::{CliError, args::CheckArgs, args::lang_or_locale, check_worker::CheckBench};
use crate::{
    exercise::{Exercise, student_file::read_student_file},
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
            if inside.is_empty() {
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
/// argument or a file that does not compile, 3 without a GPU.
pub fn run(args: &CheckArgs, extend: &dyn Fn(&mut App)) -> Result<(), CliError> {
    let jobs = jobs(args)?;
    let mut texts = Texts::default();
    texts.set_lang(lang_or_locale(args.lang));
    if args.worker {
        return work(&jobs, args, extend, &texts);
    }
    let mut compile_errors = 0;
    let mut ready = Vec::new();
    for job in jobs {
        match stage_of(&job) {
            Ok(_) => ready.push(job),
            Err(line) => {
                eprintln!("{line}");
                if args.json {
                    let result = json!({
                        "file": job.path.display().to_string(),
                        "exercise": job.exercise.number,
                        "pass": false,
                        "error": line,
                    });
                    println!("{result}");
                }
                compile_errors += 1;
            }
        }
    }
    let mut results = Vec::new();
    if !ready.is_empty() {
        crate::app::check_gpu().map_err(CliError::no_gpu)?;
        // Each file's result as soon as it is known: a class's grading shows as it goes.
        results = supervise(&ready, args, &mut |result| {
            print_result(result, args.json, &texts);
        })?;
    }
    remember_results(&results);
    let failed = results.iter().any(|r| r["pass"] != true);
    match (compile_errors, failed) {
        (0, false) => Ok(()),
        (0, true) => Err(CliError::failed("")),
        _ => Err(CliError::bad_argument("")),
    }
}

/// The worker: every job in this process, one JSON line each on stdout.
fn work(
    jobs: &[Job],
    args: &CheckArgs,
    extend: &dyn Fn(&mut App),
    texts: &Texts,
) -> Result<(), CliError> {
    let mut bench = CheckBench::new(extend);
    let view: Option<serde_json::Value> = args
        .view
        .as_deref()
        .and_then(|text| serde_json::from_str(text).ok());
    for job in jobs {
        let window_view = view
            .as_ref()
            .and_then(|v| crate::exercise::cases::Case::from_view(job.exercise, v));
        let stage = stage_of(job).map_err(CliError::bad_argument)?;
        let file = read_student_file(&job.path, stage).map_err(CliError::bad_argument)?;
        match bench.check(
            job.exercise,
            &file,
            stage,
            args.out.as_deref(),
            texts,
            window_view.as_ref(),
        ) {
            Ok(result) => println!("{result}"),
            Err(error) => {
                // A pipeline that failed stays failed in this GPU app: the parent goes on with
                // the next file in a new worker.
                let result = json!({
                    "file": job.path.display().to_string(),
                    "exercise": job.exercise.number,
                    "pass": false,
                    "error": error.line,
                });
                println!("{result}");
                return Ok(());
            }
        }
    }
    Ok(())
}

/// Runs the worker over `jobs`, a file at a time within the time limit, starting a new worker
/// after one that had to be stopped; `each` sees every result as it comes.
fn supervise(
    jobs: &[Job],
    args: &CheckArgs,
    each: &mut dyn FnMut(&Value),
) -> Result<Vec<Value>, CliError> {
    let exe = std::env::current_exe()
        .map_err(|e| CliError::failed(format!("error: cannot start the grader: {e}")))?;
    let mut results = Vec::new();
    let mut next = 0;
    while next < jobs.len() {
        let mut command = Command::new(&exe);
        command.arg("check").arg("--worker");
        if let Some(out) = &args.out {
            command.arg("--out").arg(out);
        }
        if let Some(lang) = args.lang {
            command.arg("--lang").arg(crate::text::value_name(lang));
        }
        if let Some(view) = &args.view {
            command.arg("--view").arg(view);
        }
        for job in &jobs[next..] {
            command.arg("--exercise-of").arg(format!(
                "{}={}",
                job.exercise.number,
                job.path.display()
            ));
        }
        let mut child = command
            .stdout(Stdio::piped())
            .stdin(Stdio::null())
            .spawn()
            .map_err(|e| CliError::failed(format!("error: cannot start the grader: {e}")))?;
        let stdout = child.stdout.take().expect("piped");
        let started = next;
        let (send, receive) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines() {
                let Ok(line) = line else { break };
                if send.send(line).is_err() {
                    break;
                }
            }
        });
        while next < jobs.len() {
            let job = &jobs[next];
            let (result, go_on) = match receive.recv_timeout(Duration::from_secs(args.timeout)) {
                Ok(line) => {
                    let value = serde_json::from_str(&line).unwrap_or_else(|_| {
                        json!({"file": job.path.display().to_string(), "pass": false, "error": line})
                    });
                    (Some(value), true)
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    let _ = child.kill();
                    let _ = child.wait();
                    let value = json!({
                        "file": job.path.display().to_string(),
                        "exercise": job.exercise.number,
                        "pass": false,
                        "timed_out": true,
                        "timeout_s": args.timeout,
                    });
                    (Some(value), false)
                }
                // The worker stopped (after a file whose pipeline failed, or crashing): a new
                // one goes on, unless this one gave nothing at all.
                Err(mpsc::RecvTimeoutError::Disconnected) => {
                    let value = (next == started).then(|| {
                        json!({
                            "file": job.path.display().to_string(),
                            "exercise": job.exercise.number,
                            "pass": false,
                            "error": "error: the grader stopped on this file",
                        })
                    });
                    (value, false)
                }
            };
            if let Some(result) = result {
                each(&result);
                results.push(result);
                next += 1;
            }
            if !go_on {
                break;
            }
        }
        let _ = child.wait();
    }
    Ok(results)
}

/// The table, the verdict and the diagnosis of one file (or its JSON line).
fn print_result(result: &Value, as_json: bool, texts: &Texts) {
    if as_json {
        println!("{result}");
        return;
    }
    let file = result["file"].as_str().unwrap_or_default();
    if result["timed_out"] == true {
        println!(
            "{}",
            texts.fill(text_id!("check.timed_out"), &[&file, &result["timeout_s"]])
        );
        return;
    }
    if let Some(error) = result["error"].as_str() {
        println!("{error}");
        return;
    }
    let t = |id| texts.get(id);
    println!(
        "| {} | {} | {} | {} |\n| --- | ---: | ---: | --- |",
        t(text_id!("check.case")),
        t(text_id!("check.within")),
        t(text_id!("check.worst")),
        t(text_id!("check.pass"))
    );
    let cases = result["cases"].as_array().cloned().unwrap_or_default();
    for case in &cases {
        let pass = if case["pass"] == true {
            text_id!("check.yes")
        } else {
            text_id!("check.no")
        };
        println!(
            "| {} | {:.1} % | {}/255 | {} |",
            case["case"].as_str().unwrap_or_default(),
            case["within"].as_f64().unwrap_or(0.0) * 100.0,
            case["worst"],
            t(pass)
        );
    }
    let passed = result["passed_cases"].as_u64().unwrap_or(0);
    let exercise = &result["exercise"];
    if result["pass"] == true {
        println!(
            "{}",
            fill(t(text_id!("check.passed")), &[&file, exercise, &passed])
        );
    } else {
        println!(
            "{}",
            fill(
                t(text_id!("check.failed")),
                &[&file, exercise, &passed, &cases.len()]
            )
        );
        if let Some(message) = result["diagnosis"]["message"].as_str() {
            println!("→ {message}");
        }
    }
    println!();
}

/// Where `exercise list` finds each file's last result: `.phong-lab-check.json` in its folder.
pub(crate) fn results_file(folder: &Path) -> PathBuf {
    folder.join(".phong-lab-check.json")
}

/// Records each result beside its file (for `exercise list`), by file name: passed or not.
fn remember_results(results: &[Value]) {
    for result in results {
        let Some(path) = result["file"].as_str().map(Path::new) else {
            continue;
        };
        let folder = path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let record = results_file(folder);
        let mut all: serde_json::Map<String, Value> = std::fs::read_to_string(&record)
            .ok()
            .and_then(|text| serde_json::from_str(&text).ok())
            .unwrap_or_default();
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_default();
        all.insert(name, json!({"pass": result["pass"] == true}));
        let _ = std::fs::write(&record, Value::Object(all).to_string() + "\n");
    }
}
