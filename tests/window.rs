//! The window under faults a person's desktop causes: the real binary in a virtual X server
//! (Xvfb), driven with `xdotool` as a person's hands would. It shrinks to 1×1 (the smallest
//! size X11 allows; a 0×0 window is what other systems report when minimised), is unmapped as
//! a minimised window is, loses focus while a key is held, and has a shader file deleted while
//! hot reload watches it; it runs in Korean, so the Hangul font is loaded too. After each, the app must carry on: it answers F12 with a screenshot
//! of an unchanged scene, says what happened, and quits on Esc with status 0 and no panic.
//!
//! Needs `Xvfb` and `xdotool` (Debian: `apt-get install xvfb xdotool`) besides lavapipe.

use std::{
    io::{BufRead, BufReader},
    path::{Path, PathBuf},
    process::{Child, ChildStdout, Command, Stdio},
    thread::sleep,
    time::{Duration, Instant},
};

/// Lavapipe takes a while to compile the first pipelines; a frame after that is quick.
const START_TIMEOUT: Duration = Duration::from_secs(120);
const STEP_TIMEOUT: Duration = Duration::from_secs(30);

/// A virtual X server, stopped when dropped.
struct VirtualDisplay {
    server: Child,
    name: String,
}

impl VirtualDisplay {
    fn start() -> Self {
        let mut server = Command::new("Xvfb")
            // Xvfb picks a free display number and writes it on the given descriptor.
            .args([
                "-displayfd",
                "1",
                "-screen",
                "0",
                "1280x720x24",
                "-nolisten",
                "tcp",
            ])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("Xvfb runs (Debian: apt-get install xvfb)");
        let mut line = String::new();
        BufReader::new(server.stdout.take().unwrap())
            .read_line(&mut line)
            .unwrap();
        let number = line.trim();
        assert!(!number.is_empty(), "Xvfb named no display");
        Self {
            server,
            name: format!(":{number}"),
        }
    }

    /// Runs `xdotool ARGS` on this display and returns what it printed.
    fn xdotool(&self, args: &[&str]) -> String {
        let output = Command::new("xdotool")
            .args(args)
            .env("DISPLAY", &self.name)
            .output()
            .expect("xdotool runs (Debian: apt-get install xdotool)");
        String::from_utf8_lossy(&output.stdout).into_owned()
    }
}

impl Drop for VirtualDisplay {
    fn drop(&mut self) {
        let _ = self.server.kill();
        let _ = self.server.wait();
    }
}

/// The app in its window, with a project folder of its own whose shaders hot reload watches.
struct WindowedApp {
    app: Child,
    stdout: BufReader<ChildStdout>,
    folder: PathBuf,
    window: String,
}

impl WindowedApp {
    fn start(display: &VirtualDisplay, scene: &str) -> Self {
        Self::start_with(
            display,
            &["--scene", scene, "--lang", "ko"],
            "window-faults",
        )
    }

    /// The app with `args`, in a project folder `name` of its own.
    fn start_with(display: &VirtualDisplay, args: &[&str], name: &str) -> Self {
        let folder = fresh_folder(name);
        let project = Path::new(env!("CARGO_MANIFEST_DIR"));
        for dir in ["shaders", "assets"] {
            std::fs::create_dir_all(folder.join(dir)).unwrap();
            for entry in std::fs::read_dir(project.join(dir)).into_iter().flatten() {
                let path = entry.unwrap().path();
                if path.is_file() {
                    std::fs::copy(&path, folder.join(dir).join(path.file_name().unwrap())).unwrap();
                }
            }
        }
        let runtime = folder.join("xdg");
        std::fs::create_dir_all(&runtime).unwrap();
        let mut app = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
            .args(args)
            .current_dir(&folder)
            .env("DISPLAY", &display.name)
            .env("XDG_RUNTIME_DIR", &runtime)
            // The copy's shaders, not the repository's, are the ones watched (and deleted).
            .env("CARGO_MANIFEST_DIR", &folder)
            // Inherited by every process the app starts, so a test finds its own graders
            // among those of the tests running beside it.
            .env(APP_TAG, name)
            .stdout(Stdio::piped())
            .stderr(std::fs::File::create(folder.join("stderr.log")).unwrap())
            .spawn()
            .unwrap();
        let stdout = BufReader::new(app.stdout.take().unwrap());
        let started = Instant::now();
        let window = loop {
            let found = display.xdotool(&["search", "--name", "^phong-lab$"]);
            if let Some(id) = found.lines().next() {
                break id.to_string();
            }
            let tail = || stderr_tail(&folder);
            assert!(
                started.elapsed() < START_TIMEOUT,
                "no window appeared; the app's stderr ends:\n{}",
                tail()
            );
            let status = app.try_wait().unwrap();
            assert!(
                status.is_none(),
                "the app quit early ({status:?}); its stderr ends:\n{}",
                tail()
            );
            sleep(Duration::from_millis(250));
        };
        Self {
            app,
            stdout,
            folder,
            window,
        }
    }

    /// Waits for the line the app prints that starts with `start`, and returns it.
    fn wait_for_line(&mut self, start: &str) -> String {
        let mut line = String::new();
        while !line.starts_with(start) {
            line.clear();
            assert!(
                self.stdout.read_line(&mut line).unwrap() > 0,
                "the app stopped; its stderr ends:\n{}",
                self.stderr_tail()
            );
        }
        line
    }

    fn stderr(&self) -> String {
        std::fs::read_to_string(self.folder.join("stderr.log")).unwrap_or_default()
    }

    /// The last lines of the app's stderr, for a failure's message.
    fn stderr_tail(&self) -> String {
        stderr_tail(&self.folder)
    }

    fn focus(&self, display: &VirtualDisplay) {
        display.xdotool(&["windowfocus", "--sync", &self.window]);
    }

    /// Presses F12 and waits for the PNG the app says it saved.
    fn screenshot(&mut self, display: &VirtualDisplay, timeout: Duration) -> image::RgbImage {
        self.focus(display);
        display.xdotool(&["key", "F12"]);
        let mut line = String::new();
        while !line.starts_with("screenshot: ") {
            line.clear();
            assert!(
                self.stdout.read_line(&mut line).unwrap() > 0,
                "the app stopped; its stderr ends:\n{}",
                self.stderr_tail()
            );
        }
        let path = PathBuf::from(line.trim_start_matches("screenshot: ").trim());
        let started = Instant::now();
        loop {
            // The file is written a frame or two after the message.
            if let Ok(image) = image::open(&path) {
                return image.to_rgb8();
            }
            assert!(started.elapsed() < timeout, "{} never came", path.display());
            sleep(Duration::from_millis(200));
        }
    }

    /// Presses Esc (on whatever has the focus) and waits for a clean exit: status 0, no panic,
    /// no ERROR line.
    fn quit_with_escape(&mut self, display: &VirtualDisplay) {
        display.xdotool(&["key", "Escape"]);
        let started = Instant::now();
        let status = loop {
            if let Some(status) = self.app.try_wait().unwrap() {
                break status;
            }
            assert!(started.elapsed() < STEP_TIMEOUT, "Esc did not quit");
            sleep(Duration::from_millis(200));
        };
        let log = self.stderr();
        assert!(status.success(), "exit status {status}:\n{log}");
        assert!(!log.contains("panicked"), "a panic:\n{log}");
        assert!(!log.contains("ERROR"), "an error:\n{log}");
    }

    fn assert_running(&mut self, after: &str) {
        assert!(
            self.app.try_wait().unwrap().is_none(),
            "the app quit after {after}; its stderr ends:\n{}",
            self.stderr_tail()
        );
    }
}

impl Drop for WindowedApp {
    fn drop(&mut self) {
        let _ = self.app.kill();
        let _ = self.app.wait();
        // A failed test's folder is kept, its stderr.log to read.
        if !std::thread::panicking() {
            let _ = std::fs::remove_dir_all(&self.folder);
        }
    }
}

/// Pixels brighter than black: the lit scene, with the interface left out.
fn lit_pixels(image: &image::RgbImage) -> usize {
    image
        .pixels()
        .filter(|p| p.0.iter().any(|&c| c > 8))
        .count()
}

fn differing_pixels(a: &image::RgbImage, b: &image::RgbImage) -> usize {
    assert_eq!(a.dimensions(), b.dimensions(), "the window kept its size");
    a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count()
}

#[test]
fn the_window_carries_on_through_resizes_minimising_focus_loss_and_a_deleted_shader() {
    let display = VirtualDisplay::start();
    let mut app = WindowedApp::start(&display, "crane");
    // The first frames come before lavapipe has compiled the scene's pipelines.
    let started = Instant::now();
    let first = loop {
        let shot = app.screenshot(&display, STEP_TIMEOUT);
        if lit_pixels(&shot) > 100_000 {
            break shot;
        }
        assert!(
            started.elapsed() < START_TIMEOUT,
            "the crane scene never showed"
        );
        sleep(Duration::from_secs(1));
    };

    // Shrunk to 1×1 and back.
    display.xdotool(&["windowsize", "--sync", &app.window, "1", "1"]);
    sleep(Duration::from_secs(2));
    app.assert_running("a 1×1 resize");
    display.xdotool(&["windowsize", "--sync", &app.window, "1280", "720"]);

    // Unmapped, as a minimised window is, while a stepping key is held: the window loses
    // focus before it would see the key go up.
    app.focus(&display);
    display.xdotool(&["keydown", "z"]);
    sleep(Duration::from_millis(300));
    display.xdotool(&["windowunmap", "--sync", &app.window]);
    display.xdotool(&["keyup", "z"]);
    sleep(Duration::from_secs(2));
    app.assert_running("minimising");
    display.xdotool(&["windowmap", "--sync", &app.window]);
    let back = app.screenshot(&display, STEP_TIMEOUT);
    sleep(Duration::from_millis(1500));
    let later = app.screenshot(&display, STEP_TIMEOUT);
    assert_eq!(
        differing_pixels(&back, &later),
        0,
        "the held key stopped when the focus went: the camera stands still"
    );
    // `z` moves the camera back along +z: the whole view changes and the lit floor and crane
    // shrink (a changed readout or a redrawn panel would not do either).
    let (width, height) = first.dimensions();
    assert!(
        differing_pixels(&first, &back) > (width * height / 50) as usize,
        "the key did move the camera while it was held"
    );
    assert!(
        lit_pixels(&back) < lit_pixels(&first),
        "the camera moved away: {} lit pixels before, {} after",
        lit_pixels(&first),
        lit_pixels(&back)
    );

    // A shader file deleted while hot reload watches it.
    std::fs::remove_file(app.folder.join("shaders/phong.wgsl")).unwrap();
    let started = Instant::now();
    while !app.stderr().contains("shaders/phong.wgsl was deleted") {
        assert!(
            started.elapsed() < STEP_TIMEOUT,
            "no message about the deleted shader:\n{}",
            app.stderr()
        );
        app.assert_running("the shader's deletion");
        sleep(Duration::from_millis(250));
    }
    let after_deletion = app.screenshot(&display, STEP_TIMEOUT);
    assert!(
        lit_pixels(&after_deletion) >= lit_pixels(&later),
        "the last good shader still draws the scene"
    );

    app.focus(&display);
    app.quit_with_escape(&display);
}

/// The last 20 lines of the stderr of the app run in `folder`.
fn stderr_tail(folder: &Path) -> String {
    let log = std::fs::read_to_string(folder.join("stderr.log")).unwrap_or_default();
    let lines: Vec<&str> = log.lines().collect();
    lines[lines.len().saturating_sub(20)..].join("\n")
}

/// An empty folder `name` of this run's own under the tests' temporary folder (which every
/// checkout that shares the build cache shares).
fn fresh_folder(name: &str) -> PathBuf {
    let own = format!("{name}-{}", std::process::id());
    let folder = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(own);
    let _ = std::fs::remove_dir_all(&folder);
    std::fs::create_dir_all(&folder).unwrap();
    folder
}

/// The brightest channel in the middle of the window's right third (the difference view's
/// sphere; the labels are at the top and the panel at the bottom).
fn brightest_in_the_difference_view(image: &image::RgbImage) -> u8 {
    let (w, h) = image.dimensions();
    let mut brightest = 0;
    for y in h / 8..h * 5 / 10 {
        for x in w * 2 / 3 + w / 20..w - w / 20 {
            brightest = brightest.max(*image.get_pixel(x, y).0.iter().max().unwrap());
        }
    }
    brightest
}

/// Exercise 4 opened on a wrong file: the grader names the mistake and the difference view
/// shows it; saving the right file over it reloads it, the verdict turns to a pass and the
/// difference view goes black.
#[test]
fn the_exercise_window_regrades_on_save_and_the_difference_goes_black() {
    let display = VirtualDisplay::start();
    let folder = fresh_folder("exercise-window");
    let project = Path::new(env!("CARGO_MANIFEST_DIR"));
    let file = folder.join("04-distance.wgsl");
    let wrong = project.join("tests/exercises/mistakes/04-light-reversed.wgsl");
    std::fs::copy(&wrong, &file).unwrap();
    let file_arg = file.display().to_string();
    let mut app = WindowedApp::start_with(
        &display,
        &["exercise", "4", &file_arg, "--lang", "en"],
        "exercise-window-app",
    );
    let verdict = app.wait_for_line("check: ");
    assert!(
        verdict.contains("does not pass") && verdict.contains("points the wrong way round"),
        "{verdict}"
    );
    let before = app.screenshot(&display, STEP_TIMEOUT);
    assert!(
        brightest_in_the_difference_view(&before) > 200,
        "the mistake shows"
    );
    // Saved a moment later, so that the change of time is seen.
    sleep(Duration::from_millis(1100));
    std::fs::copy(project.join("tests/exercises/04-distance.wgsl"), &file).unwrap();
    let verdict = app.wait_for_line("check: ");
    assert!(verdict.contains("passes (11 of 11 cases)"), "{verdict}");
    let started = Instant::now();
    loop {
        let after = app.screenshot(&display, STEP_TIMEOUT);
        if brightest_in_the_difference_view(&after) <= 64 {
            break;
        }
        assert!(
            started.elapsed() < STEP_TIMEOUT,
            "the difference view stayed lit"
        );
    }
    app.assert_running("the save");
    assert!(!app.stderr().contains("ERROR"), "{}", app.stderr());
}

/// The environment variable that names the test's app (`WindowedApp::start_with`'s `name`).
const APP_TAG: &str = "PHONG_LAB_TEST_APP";

/// The processes of `phong-lab check` (a grader and its worker) started by the app named
/// `app` and alive now, as (pid, process group); a zombie, ended and waiting to be reaped, is
/// not alive.
fn graders_alive(app: &str) -> Vec<(u32, u32)> {
    let tag = format!("{APP_TAG}={app}");
    let binary = std::fs::canonicalize(env!("CARGO_BIN_EXE_phong-lab")).unwrap();
    let mut found = Vec::new();
    for entry in std::fs::read_dir("/proc").unwrap().flatten() {
        let Ok(pid) = entry.file_name().to_string_lossy().parse::<u32>() else {
            continue;
        };
        let Ok(exe) = std::fs::read_link(entry.path().join("exe")) else {
            continue;
        };
        let cmdline = std::fs::read(entry.path().join("cmdline")).unwrap_or_default();
        let is_check = cmdline.split(|b| *b == 0).nth(1) == Some(b"check".as_slice());
        let environ = std::fs::read(entry.path().join("environ")).unwrap_or_default();
        let is_ours = environ.split(|b| *b == 0).any(|v| v == tag.as_bytes());
        // `stat`: pid (name) state ppid pgrp session …; after the name, pgrp is the third.
        let stat = std::fs::read_to_string(entry.path().join("stat")).unwrap_or_default();
        let fields: Vec<&str> = stat
            .rsplit_once(')')
            .map_or(vec![], |(_, rest)| rest.split_whitespace().collect());
        let alive = fields.first().is_some_and(|state| *state != "Z");
        if exe == binary && is_check && is_ours && alive {
            found.push((pid, fields[2].parse().unwrap_or(0)));
        }
    }
    found
}

/// An editor's saves: 20 in 10 s, through a temporary file and a rename (as vim and VS Code
/// save) or in place, one of them briefly empty. At every moment at most one grader (with its
/// worker) runs, and the verdict that comes is the last save's. The file deleted, the window
/// carries on; Tab leaves exercise mode for the scenes, lit by the student's formula.
#[test]
fn the_exercise_window_keeps_one_grader_through_an_editors_saves() {
    let display = VirtualDisplay::start();
    let folder = fresh_folder("exercise-editor");
    let exercises = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/exercises");
    let file = folder.join("04-distance.wgsl");
    let wrong = ["mistakes/04-light-reversed.wgsl", "mistakes/04-blinn.wgsl"]
        .map(|name| std::fs::read_to_string(exercises.join(name)).unwrap());
    let right = std::fs::read_to_string(exercises.join("04-distance.wgsl")).unwrap();
    std::fs::write(&file, &wrong[0]).unwrap();
    let file_arg = file.display().to_string();
    let name = "exercise-editor-app";
    let mut app = WindowedApp::start_with(
        &display,
        &["exercise", "4", &file_arg, "--lang", "en"],
        name,
    );
    let mut most = 0;
    let watch = |most: &mut usize| {
        let groups: std::collections::BTreeSet<u32> = graders_alive(name)
            .iter()
            .map(|(_, group)| *group)
            .collect();
        *most = (*most).max(groups.len());
    };
    for save in 0..20 {
        let text = if save == 19 { &right } else { &wrong[save % 2] };
        if save % 2 == 0 {
            let temporary = folder.join(".04-distance.wgsl.swp");
            std::fs::write(&temporary, text).unwrap();
            std::fs::rename(&temporary, &file).unwrap();
        } else {
            // In place, caught empty for a moment.
            std::fs::write(&file, "").unwrap();
            sleep(Duration::from_millis(20));
            std::fs::write(&file, text).unwrap();
        }
        for _ in 0..5 {
            watch(&mut most);
            sleep(Duration::from_millis(100));
        }
    }
    // Verdicts of saves whose grader ended before the next save may come first.
    loop {
        let line = app.wait_for_line("check: ");
        watch(&mut most);
        if line.contains("passes (11 of 11 cases)") {
            break;
        }
    }
    // Seen at all, so the count is of this app's graders (and not of none found).
    assert_eq!(
        most,
        1,
        "{most} graders ran at once (0: none was seen); the app's stderr ends:\n{}",
        app.stderr_tail()
    );
    app.assert_running("the saves");

    std::fs::remove_file(&file).unwrap();
    sleep(Duration::from_millis(1500));
    app.assert_running("the file was deleted");
    let exercise_mode = app.screenshot(&display, STEP_TIMEOUT);
    display.xdotool(&["key", "Tab"]);
    // The solar scene, lit by the student's formula: most of the window changes (the three
    // views and the panel go), and the formula's note says whose formula draws.
    let started = Instant::now();
    loop {
        let scene = app.screenshot(&display, STEP_TIMEOUT);
        if differing_pixels(&exercise_mode, &scene) > (1280 * 720) / 5 {
            break;
        }
        assert!(
            started.elapsed() < STEP_TIMEOUT,
            "Tab left exercise mode on screen"
        );
    }
    app.quit_with_escape(&display);
    // No verdict after the last save's.
    let rest = std::io::read_to_string(&mut app.stdout).unwrap();
    assert!(!rest.contains("check: "), "a later verdict:\n{rest}");
    sleep(Duration::from_millis(500));
    assert_eq!(graders_alive(name), [], "a grader outlived the window");
}

/// A number of the state JSON at `path` (`crane.middle_yaw_deg`), or the array there.
fn state_at<'a>(state: &'a serde_json::Value, path: &str) -> &'a serde_json::Value {
    path.split('.').fold(state, |value, key| &value[key])
}

fn numbers(value: &serde_json::Value) -> Vec<f64> {
    match value {
        serde_json::Value::Array(items) => items.iter().filter_map(|v| v.as_f64()).collect(),
        other => other.as_f64().into_iter().collect(),
    }
}

/// F8 in the window records a play: a key tapped, a key held down (auto-repeating, as X
/// repeats it), `F3`'s edit and a motion started and stopped; F8 again saves it with the
/// state the window ended in. Replayed headless, the play ends in that state: the toggles and
/// the frame exactly, what moved within two fixed frames of its motion (each key lands on the
/// 1/60 s frame nearest its time, so a motion a key starts and another stops may start up to
/// one frame early or late and stop so too).
#[test]
fn a_play_recorded_in_the_window_replays_headless_to_the_state_it_ended_in() {
    let display = VirtualDisplay::start();
    let args = ["--scene", "crane", "--lang", "en"];
    let mut app = WindowedApp::start_with(&display, &args, "window-record");
    // Some frames first: the recording starts the scene again, whatever it was doing.
    app.screenshot(&display, STEP_TIMEOUT);
    app.focus(&display);
    display.xdotool(&["key", "z", "F8"]);
    sleep(Duration::from_millis(700));
    display.xdotool(&["key", "b"]);
    display.xdotool(&["keydown", "x"]);
    sleep(Duration::from_millis(1200));
    display.xdotool(&["keyup", "x"]);
    display.xdotool(&["key", "F3", "n"]);
    sleep(Duration::from_millis(800));
    display.xdotool(&["key", "n"]);
    sleep(Duration::from_millis(300));
    display.xdotool(&["key", "F8"]);
    let line = app.wait_for_line("play: ");
    let play_path = PathBuf::from(line.trim_start_matches("play: ").trim());
    app.assert_running("F8 saved the play");

    let play = phong_lab::play::Play::read(&play_path).expect("the play parses");
    assert_eq!(play.header.scene.as_deref(), Some("crane"));
    let tokens: Vec<String> = play
        .steps
        .iter()
        .filter_map(|step| match step {
            phong_lab::play::PlayStep::Key(key) => key.token(),
            phong_lab::play::PlayStep::Edit(_) => None,
        })
        .collect();
    for expected in ["down=b", "down=x", "repeat=x", "up=x", "down=F3", "down=n"] {
        assert!(
            tokens.iter().any(|t| t == expected),
            "{expected} in {tokens:?}"
        );
    }
    assert!(
        !tokens.iter().any(|t| t.contains("F8") || t == "down=z"),
        "{tokens:?}"
    );
    let read = |path: &Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
    };
    let window = read(&play_path.with_extension("state.json"));

    let replayed = app.folder.join("replayed.json");
    let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
        .arg("render")
        .arg(format!("--keys=@{}", play_path.display()))
        .args(["--width", "64", "--height", "36", "--out"])
        .arg(app.folder.join("replayed.png"))
        .arg("--state")
        .arg(&replayed)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success() && stderr.is_empty(), "{stderr}");
    let replayed = read(&replayed);
    for exact in [
        "scene",
        "frame",
        "lighting",
        "crane.moving",
        "headlamp.on",
        "camera.projection",
    ] {
        assert_eq!(
            state_at(&replayed, exact),
            state_at(&window, exact),
            "{exact}"
        );
    }
    assert_eq!(
        state_at(&window, "lighting.shading"),
        "flat",
        "F3 was recorded"
    );
    // The crane's speeds: 2 units a second, 60° a second; the camera steps by keys.
    let step = 1.0 / 60.0;
    for (moved, tolerance) in [
        ("crane.lower_body", 2.0 * 2.0 * step),
        ("crane.middle_yaw_deg", 60.0 * 2.0 * step),
        ("camera.position", 1e-4),
    ] {
        let (a, b) = (
            numbers(state_at(&window, moved)),
            numbers(state_at(&replayed, moved)),
        );
        assert!(!a.is_empty() && a.len() == b.len(), "{moved}: {a:?} {b:?}");
        let off = a
            .iter()
            .zip(&b)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            off <= tolerance,
            "{moved}: the window's {a:?}, the replay's {b:?}"
        );
    }
    app.quit_with_escape(&display);
}
