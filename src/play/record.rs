//! Recording a play (`F8` in the window): the scene starts again, and every key down, repeat
//! and up and every edit of the panel is written at the fixed-clock frame it happened in — the
//! window's own frame times added up and counted in the 1/60 s frames a headless replay runs.
//! `F8` again writes `plays/<scene>-<date>-<time>.keys` and, beside it, the scene's `--state`
//! at that moment (`.state.json`), which the replay's equals.
//!
//! Off, it reads the frame's messages and does nothing else.

use std::{
    path::{Path, PathBuf},
    time::{Duration, SystemTime},
};

use bevy::{
    ecs::system::SystemParam,
    input::{ButtonState, keyboard::KeyboardInput},
    platform::collections::HashMap,
    prelude::*,
};

use super::PlayHeader;
use crate::{
    AppSet,
    input::{GlobalAction, keymap::KeyboardTaken, keymap::Triggered, keys::KeyName},
    lab::{edit_text::ScriptEdit, edits::Edit},
    material::{LightingSettings, RenderScale, student::LoadedSceneFormula},
    scenes::{Scene, kit::report::scene_report},
    schedule::FRAME_TIME,
    text::Texts,
};

/// The recorder: whether a play is being recorded, and the last one saved.
#[derive(Resource, Default)]
pub struct Recorder {
    recording: Option<Recording>,
    /// The files of the last play saved: the play and the state it ended in.
    pub saved: Option<(PathBuf, PathBuf)>,
}

struct Recording {
    /// The scene's time since it started again, at the end of this frame…
    elapsed: Duration,
    /// …and at its start.
    before: Duration,
    /// Frames the steps written so far run.
    written: u64,
    /// The play after the header: one line a frame that has steps, the last one open for
    /// more (one string: a long recording takes little memory).
    text: String,
    /// The keys down, by physical key, as their press was written (Shift may be up by
    /// their release).
    down: HashMap<KeyCode, KeyName>,
    header: PlayHeader,
    started: SystemTime,
    stop: bool,
}

impl Recorder {
    /// Whether a play is being recorded.
    pub fn is_recording(&self) -> bool {
        self.recording.is_some()
    }

    /// The seconds recorded so far (of the scene's clock).
    pub fn seconds(&self) -> f32 {
        self.recording
            .as_ref()
            .map_or(0.0, |r| r.elapsed.as_secs_f32())
    }

    /// The steps written so far (the header's aside).
    pub fn steps(&self) -> usize {
        self.recording.as_ref().map_or(0, |r| {
            r.text
                .lines()
                .filter(|line| !line.starts_with('#'))
                .map(|line| line.split_whitespace().count())
                .sum()
        })
    }

    /// Starts recording (the scene is the caller's to start again), from the settings the
    /// scene is shown with: they are the play's first steps (the formula's only where the
    /// header names a student's file).
    pub fn start(&mut self, header: PlayHeader, settings: &LightingSettings) {
        let mut first = vec![
            Edit::Shading(settings.shading),
            Edit::Options(settings.options),
            Edit::Compare(settings.compare),
        ];
        // Which formula only where a student's was loaded: a play recorded without one keeps
        // the `--formula` a replay is given (a lab's hand-in is the play lit by the file).
        if header.formula.is_some() {
            first.push(Edit::StudentFormula(settings.student_formula));
        }
        let edits: Vec<String> = first
            .iter()
            .filter_map(|edit| ScriptEdit::write(edit, |_| None))
            .map(|text| format!("edit={text}"))
            .collect();
        self.recording = Some(Recording {
            elapsed: Duration::ZERO,
            before: Duration::ZERO,
            written: 0,
            text: format!("# the settings as the recording began\n{}", edits.join(" ")),
            down: HashMap::default(),
            header,
            started: SystemTime::now(),
            stop: false,
        });
    }
}

impl Recording {
    /// The frame of the fixed clock the current frame's input belongs to: the one starting
    /// nearest the start of this frame, whose motion the window's frame took from there on
    /// (a key read in a frame moves things for the whole of it); never before a frame
    /// already written.
    fn frame(&self) -> u64 {
        steps(self.before).max(self.written)
    }

    /// The frames the play runs to the end of this frame: the fixed frames nearest the time,
    /// and at least one after the last written (its steps need a frame to be read).
    fn frames(&self) -> u64 {
        steps(self.elapsed).max(self.written + 1)
    }

    /// Writes `token` at the current frame, after the wait that brings the play there.
    fn write(&mut self, token: String) {
        let frame = self.frame();
        if frame > self.written {
            let wait = frame - self.written;
            self.text.push_str(&format!("\nwait={wait}"));
            self.written = frame;
        }
        self.text.push(' ');
        self.text.push_str(&token);
    }
}

/// The recorder's systems; the window's app adds them (a headless app can too, to time them).
pub fn plugin(app: &mut App) {
    app.init_resource::<Recorder>()
        .add_systems(First, advance_clock.after(bevy::time::TimeSystems))
        .add_systems(PreUpdate, record_keys)
        .add_systems(
            Update,
            (
                record_edits.in_set(AppSet::Input),
                start_or_stop.in_set(AppSet::Control),
            ),
        )
        .add_systems(Last, save_when_stopped);
}

/// The fixed frames nearest `time`.
fn steps(time: Duration) -> u64 {
    (time.as_secs_f64() / FRAME_TIME.as_secs_f64()).round() as u64
}

fn advance_clock(time: Res<Time<Virtual>>, mut recorder: ResMut<Recorder>) {
    if let Some(recording) = recorder.bypass_change_detection().recording.as_mut() {
        recording.before = recording.elapsed;
        recording.elapsed += time.delta();
    }
}

/// Every key message, F8's aside, as a `down=`, `repeat=` or `up=` step; none while a text
/// field of the interface has the keys (they type there, and the panel's edit is written).
fn record_keys(
    mut keys: MessageReader<KeyboardInput>,
    taken: Option<Res<KeyboardTaken>>,
    mut recorder: ResMut<Recorder>,
) {
    let Some(recording) = recorder.bypass_change_detection().recording.as_mut() else {
        keys.clear();
        return;
    };
    if taken.is_some_and(|taken| taken.0) {
        keys.clear();
        return;
    }
    for key in keys.read() {
        if key.key_code == KeyCode::F8 {
            continue;
        }
        let step = match (key.state, key.repeat) {
            (ButtonState::Pressed, false) => KeyName::of_logical(&key.logical_key).map(|name| {
                recording.down.insert(key.key_code, name);
                format!("down={}", name.token())
            }),
            (ButtonState::Pressed, true) => recording
                .down
                .get(&key.key_code)
                .map(|name| format!("repeat={}", name.token())),
            // A key that went down before the recording began has no up either.
            (ButtonState::Released, _) => recording
                .down
                .remove(&key.key_code)
                .map(|name| format!("up={}", name.token())),
        };
        if let Some(step) = step {
            recording.write(step);
        }
    }
}

/// The panel's edits, at the frame they take effect in. The edits the keys make (`F3`…`F6`)
/// are left out: their keys are written.
fn record_edits(
    mut edits: MessageReader<Edit>,
    names: Query<&Name>,
    mut recorder: ResMut<Recorder>,
) {
    let Some(recording) = recorder.bypass_change_detection().recording.as_mut() else {
        edits.clear();
        return;
    };
    for edit in edits.read() {
        let from_a_key = matches!(
            edit,
            Edit::NextShadingMode
                | Edit::ToggleSpecularModel
                | Edit::ToggleCompare
                | Edit::ToggleFormula
        );
        let name = |entity: Entity| names.get(entity).ok().map(|n| n.to_string());
        if let (false, Some(text)) = (from_a_key, ScriptEdit::write(edit, name)) {
            recording.write(format!("edit={text}"));
        }
    }
}

/// How the scene is shown: what a play's header and first steps say.
#[derive(SystemParam)]
struct Shown<'w> {
    settings: Res<'w, LightingSettings>,
    texts: Option<Res<'w, Texts>>,
    loaded: Res<'w, LoadedSceneFormula>,
    scale: Option<Res<'w, RenderScale>>,
}

/// `F8`: starts a recording (the scene starts again, so the replay's first frame is the
/// scene's), or asks the one running to stop at the end of this frame.
fn start_or_stop(
    mut triggered: MessageReader<Triggered<GlobalAction>>,
    mut recorder: ResMut<Recorder>,
    scene: Res<State<Scene>>,
    mut next: ResMut<NextState<Scene>>,
    shown: Shown,
) {
    for Triggered(action) in triggered.read() {
        if *action != GlobalAction::Record {
            continue;
        }
        if let Some(recording) = recorder.recording.as_mut() {
            recording.stop = true;
            continue;
        }
        let loaded = &shown.loaded;
        let formula = loaded
            .formula
            .as_ref()
            .map(|_| absolute(Path::new(&loaded.file)));
        let header = PlayHeader {
            scene: Some(scene.get().name().to_string()),
            lang: shown.texts.as_ref().map(|texts| texts.lang()),
            formula,
            render_scale: shown.scale.as_ref().map(|scale| scale.0),
        };
        recorder.start(header, &shown.settings);
        next.set(*scene.get());
    }
}

fn absolute(path: &Path) -> PathBuf {
    std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
}

/// At the end of the frame `F8` stopped: the play's last wait, its file and the state beside it.
fn save_when_stopped(world: &mut World) {
    let stopping = world
        .resource::<Recorder>()
        .recording
        .as_ref()
        .is_some_and(|r| r.stop);
    if !stopping {
        return;
    }
    let mut recording = world
        .resource_mut::<Recorder>()
        .recording
        .take()
        .expect("stopping");
    let frames = recording.frames();
    let wait = frames - recording.written;
    recording.text.push_str(&format!("\nwait={wait}\n"));
    let scene = recording.header.scene.clone().unwrap_or_default();
    let state = scene_report(world, frames as u32);
    match save(&recording, frames, &scene, &state) {
        Ok((play, state)) => {
            println!("play: {}", play.display());
            world.resource_mut::<Recorder>().saved = Some((play, state));
        }
        Err(e) => error!("could not save the play: {e}"),
    }
}

fn save(
    recording: &Recording,
    frames: u64,
    scene: &str,
    state: &serde_json::Value,
) -> std::io::Result<(PathBuf, PathBuf)> {
    std::fs::create_dir_all("plays")?;
    let folder = absolute(Path::new("plays"));
    let stamp = utc_stamp(recording.started);
    // `crane-20261220-034012`: the date and the time, UTC.
    let compact = stamp.replace([':', '-'], "").replace(' ', "-");
    let base = (1..)
        .map(|n| match n {
            1 => format!("{scene}-{compact}"),
            n => format!("{scene}-{compact}-{n}"),
        })
        .find(|base| !folder.join(format!("{base}.keys")).exists())
        .expect("some number is free");
    let seconds = frames as f64 * FRAME_TIME.as_secs_f64();
    let mut text = format!(
        "# phong-lab play, recorded in the window {stamp} UTC: {frames} frames ({seconds:.1} s at 60 a second)\n\
         # replay: phong-lab render --keys @plays/{base}.keys --width 640 --height 360 --animation play.png --state end.json\n"
    );
    for line in recording.header.lines() {
        text.push_str(&line);
        text.push('\n');
    }
    text.push_str(&recording.text);
    let (play, state_path) = (
        folder.join(format!("{base}.keys")),
        folder.join(format!("{base}.state.json")),
    );
    let state_text = serde_json::to_string_pretty(state).expect("the report is plain JSON") + "\n";
    write_whole(&state_path, &state_text)?;
    write_whole(&play, &text)?;
    Ok((play, state_path))
}

/// Writes the file whole or not at all: into a hidden file beside it, then renamed.
fn write_whole(path: &Path, text: &str) -> std::io::Result<()> {
    let name = path.file_name().expect("a file").to_string_lossy();
    let partial = path.with_file_name(format!(".{name}.writing"));
    std::fs::write(&partial, text)?;
    std::fs::rename(&partial, path)
}

/// `2026-12-20 03:40:12`, of the clock's UTC time.
fn utc_stamp(time: SystemTime) -> String {
    let seconds = time
        .duration_since(SystemTime::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let (days, rest) = (seconds / 86_400, seconds % 86_400);
    let (year, month, day) = civil_from_days(days as i64);
    let (h, m, s) = (rest / 3600, rest % 3600 / 60, rest % 60);
    format!("{year:04}-{month:02}-{day:02} {h:02}:{m:02}:{s:02}")
}

/// The calendar date `days` after 1970-01-01 (Howard Hinnant's `civil_from_days`).
fn civil_from_days(days: i64) -> (i64, u32, u32) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let month = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let year = yoe + era * 400 + i64::from(month <= 2);
    (year, month, day)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dates_are_the_calendars() {
        assert_eq!(civil_from_days(0), (1970, 1, 1));
        assert_eq!(civil_from_days(20_442), (2025, 12, 20));
        assert_eq!(civil_from_days(11_016), (2000, 2, 29));
        let stamp = utc_stamp(SystemTime::UNIX_EPOCH + Duration::from_secs(86_400 + 3_723));
        assert_eq!(stamp, "1970-01-02 01:02:03");
    }

    /// Input lands on the fixed-clock frame that starts nearest the window frame's start: a
    /// window frame from 50 ms to 100 ms moved things from 50 ms on, as fixed frames 3… do.
    #[test]
    fn a_window_frame_becomes_the_nearest_fixed_frame() {
        let mut recorder = Recorder::default();
        recorder.start(PlayHeader::default(), &LightingSettings::default());
        let recording = recorder.recording.as_mut().unwrap();
        let at = |recording: &mut Recording, from: u64, to: u64| {
            recording.before = Duration::from_millis(from);
            recording.elapsed = Duration::from_millis(to);
        };
        // Keys of the first frame go on the line of the settings: both are frame 0's.
        at(recording, 0, 40);
        recording.write("down=c".into());
        at(recording, 50, 100);
        recording.write("down=Up".into());
        recording.write("down=y".into());
        at(recording, 1050, 1100);
        recording.write("up=Up".into());
        let lines: Vec<&str> = recording.text.lines().collect();
        assert_eq!(lines[0], "# the settings as the recording began");
        assert!(
            lines[1].starts_with("edit=mode:phong edit=options:ambient+diffuse+specular:phong")
        );
        assert!(
            lines[1].ends_with("edit=compare:off down=c"),
            "{}",
            lines[1]
        );
        assert_eq!(lines[2], "wait=3 down=Up down=y");
        assert_eq!(lines[3], "wait=60 up=Up");
        assert_eq!(recording.frames(), 66, "1.1 s");
        // The clock never goes back: a frame shorter than one step lands on the last written,
        // and the play runs a frame past it.
        at(recording, 1051, 1052);
        recording.write("down=b".into());
        assert!(recording.text.ends_with("wait=60 up=Up down=b"));
        assert_eq!(recording.frames(), 64);
        assert_eq!(
            recorder.steps(),
            3 + 5 + 2,
            "the settings, the keys and the waits"
        );
        let play = crate::play::Play::parse(&recorder.recording.unwrap().text).unwrap();
        assert_eq!(
            play.frames(),
            63,
            "the waits bring the play to the last step's frame"
        );
    }
}
