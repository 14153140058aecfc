//! Exercise mode in the window (`phong-lab exercise N FILE`): the probe split in three —
//! **yours | expected | difference** (|yours − the course's formula| × 32, so one step of
//! 1/255 shows) — the file watched as editors save it ([`FileWatch`]: a save reloads it; a file
//! that does not compile is shown with its line and column, and the last good version keeps
//! drawing, as it does while the file is gone), and the grader run in the background on every
//! good save, its verdict in the panel and on stdout. One grader runs at a time: a save while
//! one runs stops it (its process and its worker) before the next starts, so the verdict shown
//! is the newest save's. The light keys, the camera orbit and `g` (fine / coarse sphere) work
//! as in the other scenes. `Tab` leaves exercise mode for the labs' scenes, lit by the student's
//! formula ([`scene_formula`](super::scene_formula)).

use std::{
    path::PathBuf,
    process::{Child, Command, Stdio},
    sync::{Mutex, mpsc},
    time::SystemTime,
};

use bevy::{camera::visibility::RenderLayers, prelude::*};

use super::{
    Exercise,
    cases::SPOT_CONE_DEG,
    report::FileResult,
    student_file::read_student_file,
    watch::{FileChange, FileWatch},
};
use crate::{
    AppSet,
    input::{keymap::Binding, keymap::Triggered, keys::KeyName},
    lab::compare::{CompareArea, third},
    lighting::{LightKind, SurfaceCoefficients},
    material::{
        LightingSettings, PhongLight, PhongMaterial, ShadingMode,
        student::{StudentFormula, StudentStage, StudentView, install_student_formula},
    },
    scenes::{
        Scene,
        kit::{
            CameraOrbit, ImageStore, LightKeys, LightStart, add_lit_scene, motion::Sign,
            scene_camera,
        },
    },
    text_id,
};

/// The exercise window's scene (`--scene` does not list it: `exercise N` opens it).
pub const SCENE: Scene = Scene::new("exercise");

const YOURS: StudentFormula = StudentFormula(1);
const DIFFERENCE: StudentFormula = StudentFormula(2);

/// The exercise and the file the window shows.
#[derive(Resource, Clone, Debug)]
pub struct ExerciseWindow {
    /// Which exercise.
    pub exercise: &'static Exercise,
    /// The student's file.
    pub file: PathBuf,
    /// The language of the grader's verdicts.
    pub lang: crate::text::Lang,
    /// Each good save is graded (`false`: drawn only, as `bench --scene exercise` draws it).
    pub graded: bool,
    /// How much the verdicts tell (`--hint`).
    pub hint: super::repair::Hint,
}

/// Where the student's file stands, for the panel.
#[derive(Resource, Default, Debug)]
pub struct ExerciseStatus {
    /// The file's last compile error (the last good version is drawn meanwhile).
    pub error: Option<String>,
    /// The grader's last verdict, the diagnosis, and whether it passed; `None` while it runs.
    pub verdict: Option<(String, bool)>,
    /// The grader is checking the last good save.
    pub checking: bool,
    /// The file is not there (the last good version is drawn meanwhile).
    pub gone: bool,
    /// The fine sphere is shown (`g`: the coarse 16 × 8 one).
    pub fine: bool,
    watch: FileWatch,
    /// When the last good save was installed, and the frames drawn since.
    installed: Option<(SystemTime, u32)>,
    grader: Option<Grader>,
}

/// The grader of one save: `phong-lab check` in a process group of its own with its worker.
/// Dropping it stops both, if they still run, and reaps the check.
#[derive(Debug)]
struct Grader {
    child: Mutex<Child>,
    answer: Mutex<mpsc::Receiver<String>>,
}

impl Drop for Grader {
    fn drop(&mut self) {
        let Ok(child) = self.child.get_mut() else {
            return;
        };
        if matches!(child.try_wait(), Ok(None)) {
            #[cfg(unix)]
            // SAFETY: `kill` has no memory effects; the group is the check's own (its id is
            // the check's pid, not yet reaped, so not reused).
            unsafe {
                libc::kill(-(child.id() as libc::pid_t), libc::SIGKILL);
            }
            #[cfg(not(unix))]
            let _ = child.kill();
        }
        let _ = child.wait();
        // Its copy of the file goes with it (the next grader writes its own).
        let _ = std::fs::remove_dir_all(snapshot_folder());
    }
}

/// The window's own keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExerciseAction {
    /// Fine / coarse sphere.
    Sphere,
    /// The camera orbits the sphere's vertical axis (again: stop).
    Orbit(Sign),
}

const KEYS: &[Binding<ExerciseAction>] = &[
    Binding::once(
        KeyName::Char('a'),
        ExerciseAction::Orbit(Sign::Plus),
        text_id!("exercise.key.orbit"),
    ),
    Binding::once(
        KeyName::Char('A'),
        ExerciseAction::Orbit(Sign::Minus),
        text_id!("exercise.key.orbit"),
    ),
    Binding::once(
        KeyName::Char('g'),
        ExerciseAction::Sphere,
        text_id!("exercise.key.sphere"),
    ),
];

const LIGHT_KEYS: LightKeys = LightKeys {
    revolve: text_id!("exercise.light_revolve"),
    stop: text_id!("light.stop"),
    on_off: true,
};

/// The window's keys as the help overlay and `phong-lab keys` list them: the shared light
/// keys, then its own.
pub fn help_lines() -> Vec<crate::input::keymap::HelpLine> {
    let mut lines = crate::input::keymap::help_lines(&crate::scenes::kit::light_keys(LIGHT_KEYS));
    lines.extend(crate::input::keymap::help_lines(KEYS));
    lines
}

/// Which of the three views an entity belongs to.
#[derive(Component, Clone, Copy, Debug, PartialEq, Eq)]
pub struct ExerciseView(pub usize);

/// The exercise window for `window`.
pub fn plugin(window: ExerciseWindow) -> impl Fn(&mut App) {
    move |app: &mut App| {
        let title = text_id!("exercise.scene_title");
        add_lit_scene(app, SCENE, title, LIGHT_KEYS, KEYS, |_| default());
        app.insert_resource(window.clone())
            .insert_resource(ExerciseStatus {
                fine: true,
                ..default()
            })
            .add_systems(OnEnter(SCENE), spawn)
            .add_systems(OnExit(SCENE), leave_for_the_scenes)
            .add_systems(
                Update,
                (
                    (watch_file, apply_keys, keep_the_course_formula).in_set(AppSet::Control),
                    (arrange_views, read_verdict, report_redraw).in_set(AppSet::Presentation),
                )
                    .run_if(in_state(SCENE)),
            );
        let exercise = window.exercise;
        app.add_plugins(super::scene_formula::plugin(
            exercise,
            window.file.clone(),
            false,
        ));
        let mut settings = app.world_mut().resource_mut::<LightingSettings>();
        settings.options = exercise.terms;
        settings.shading = match exercise.stage {
            StudentStage::Vertex => ShadingMode::Gouraud,
            StudentStage::Fragment => ShadingMode::Phong,
        };
    }
}

/// The expected view is the course's formula: `F6` has nothing to switch here.
fn keep_the_course_formula(mut settings: ResMut<LightingSettings>) {
    if settings.student_formula {
        settings.student_formula = false;
    }
}

/// `Tab` leaves exercise mode for the labs' scenes, lit by the student's formula with every
/// term (the exercise's views and panel go with the scene, and its grader is stopped); `R`
/// there comes back to this, not to the exercise's settings.
fn leave_for_the_scenes(
    mut status: ResMut<ExerciseStatus>,
    mut settings: ResMut<LightingSettings>,
    startup: Option<ResMut<crate::lab::edits::StartupSettings>>,
) {
    status.grader = None;
    status.checking = false;
    settings.student_formula = true;
    settings.options = default();
    if let Some(mut startup) = startup {
        startup.0 = *settings;
    }
}

fn sphere_mesh(fine: bool) -> Mesh {
    let (sectors, stacks) = if fine { (64, 32) } else { (16, 8) };
    Sphere::new(1.0).mesh().uv(sectors, stacks)
}

fn spawn(
    window: Res<ExerciseWindow>,
    mut commands: Commands,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<PhongMaterial>>,
    (mut images, mut store): (ResMut<Assets<Image>>, ResMut<ImageStore>),
) {
    let exercise = window.exercise;
    let scope = DespawnOnExit(SCENE);
    // Far enough for the sphere to fit a third of a 16:9 window.
    let camera = Transform::from_xyz(0.0, 0.0, 4.6).looking_at(Vec3::ZERO, Vec3::Y);
    let main = commands
        .spawn((
            ExerciseView(0),
            scene_camera("yours camera", camera),
            CameraOrbit::about(Vec3::ZERO, 30.0),
            RenderLayers::layer(1),
            scope.clone(),
        ))
        .id();
    for index in 1..3 {
        commands.spawn((
            ExerciseView(index),
            crate::scenes::kit::formula_camera(),
            Camera {
                order: index as isize,
                ..default()
            },
            Projection::Perspective(PerspectiveProjection::default()),
            Transform::IDENTITY,
            RenderLayers::layer(index + 1),
            ChildOf(main),
        ));
    }
    let mesh = meshes.add(sphere_mesh(true));
    let texture = exercise.textured.then(|| {
        store.image(
            "checker",
            crate::texture::TextureFilter::Linear,
            &mut images,
        )
    });
    let surface = SurfaceCoefficients {
        color: Vec3::new(1.0, 0.5, 0.3),
        ka: 0.3,
        kd: 0.8,
        ks: 0.6,
        shininess: 32.0,
    };
    for (index, student) in [(0, Some(YOURS)), (1, None), (2, Some(DIFFERENCE))] {
        let mut material = PhongMaterial::from(surface);
        material.texture = texture.clone();
        material.student = student;
        commands.spawn((
            Name::new(["your sphere", "expected sphere", "difference sphere"][index]),
            ExerciseView(index),
            Mesh3d(mesh.clone()),
            MeshMaterial3d(materials.add(material)),
            RenderLayers::layer(index + 1),
            scope.clone(),
        ));
    }
    let position = Vec3::new(2.0, 2.0, 2.5);
    let mut light = PhongLight {
        attenuation: exercise.attenuation,
        ..default()
    };
    if exercise.attenuation != crate::lighting::Attenuation::None {
        light.intensity = 3.5;
    }
    if exercise.spot {
        light.kind = LightKind::Spot {
            direction: -position,
            inner_deg: SPOT_CONE_DEG.0,
            outer_deg: SPOT_CONE_DEG.1,
        };
    }
    commands.spawn((LightStart::new(light, position).spawn(), scope));
}

/// Follows the file: a new good version is drawn and graded (the grader of the one before
/// stopped), a bad one reported; a file that is gone keeps the last good version.
fn watch_file(
    time: Res<Time<Real>>,
    window: Res<ExerciseWindow>,
    mut status: ResMut<ExerciseStatus>,
    mut shaders: ResMut<Assets<Shader>>,
    cameras: Query<&GlobalTransform, With<CameraOrbit>>,
    lights: Query<(&PhongLight, &GlobalTransform), With<LightStart>>,
) {
    let status = &mut *status;
    match status.watch.poll(time.delta(), &window.file) {
        Some(FileChange::Saved) => status.gone = false,
        Some(FileChange::Gone) => {
            status.gone = true;
            return;
        }
        None => return,
    }
    let exercise = window.exercise;
    match read_student_file(&window.file, exercise.stage) {
        Ok(file) => {
            let name = window.file.display().to_string();
            for (formula, view) in [
                (YOURS, StudentView::Yours),
                (DIFFERENCE, StudentView::Difference),
            ] {
                install_student_formula(
                    &mut shaders,
                    formula,
                    &file.source,
                    &name,
                    exercise.stage,
                    view,
                );
            }
            status.error = None;
            let saved = std::fs::metadata(&window.file).and_then(|m| m.modified());
            status.installed = Some((saved.unwrap_or_else(|_| SystemTime::now()), 0));
            status.verdict = None;
            status.checking = window.graded;
            // The last save's grader, if it still runs, is stopped before this one starts.
            status.grader = None;
            let view = current_view(&cameras, &lights, status.fine);
            if window.graded {
                status.grader = start_grader(&window, &file.source, &view);
            }
        }
        Err(line) => {
            println!("{line}");
            status.error = Some(line);
        }
    }
}

/// Says, on stdout, how long after a save the new version was on screen: the first frame after
/// which no pipeline is left compiling (the render world reports a frame or two late).
fn report_redraw(
    window: Res<ExerciseWindow>,
    mut status: ResMut<ExerciseStatus>,
    report: Res<crate::material::shader_guard::SharedPipelineReport>,
) {
    let Some((saved, frames)) = status.installed.filter(|_| window.graded) else {
        return;
    };
    let report = report.get();
    if frames >= 3 && report.waiting == 0 && report.errors.is_empty() {
        let after = SystemTime::now().duration_since(saved).unwrap_or_default();
        println!("drawn: {} ms after the save", after.as_millis());
        status.installed = None;
    } else {
        status.installed = Some((saved, frames + 1));
    }
}

/// What the window shows, for the grader to grade beside its cases (see `Case::from_view`).
fn current_view(
    cameras: &Query<&GlobalTransform, With<CameraOrbit>>,
    lights: &Query<(&PhongLight, &GlobalTransform), With<LightStart>>,
    fine: bool,
) -> serde_json::Value {
    let camera = cameras.iter().next().map_or(Vec3::Z, |t| t.translation());
    let (light, at) = lights
        .iter()
        .next()
        .map_or((PhongLight::default(), Vec3::Z), |(l, t)| {
            (l.clone(), t.translation())
        });
    let sphere = if fine { [64, 32] } else { [16, 8] };
    serde_json::json!({
        "camera": camera.to_array(),
        "light": at.to_array(),
        "color": light.color.to_array(),
        "intensity": if light.on { light.intensity } else { 0.0 },
        "sphere": sphere,
    })
}

/// Where the grader reads the version the window drew: a copy, since the editor may be
/// writing the file again by the time the grader starts. It has the file's name, which the
/// exercise is read from.
fn snapshot_path(window: &ExerciseWindow) -> PathBuf {
    snapshot_folder().join(window.file.file_name().unwrap_or_default())
}

fn snapshot_folder() -> PathBuf {
    std::env::temp_dir().join(format!("phong-lab-exercise-{}", std::process::id()))
}

/// `phong-lab check` of `source` (the version on screen) with `--exercise N --json`, in a
/// process group of its own, with the window's `view` graded beside the cases; its line comes
/// back on the channel, naming the student's file.
fn start_grader(window: &ExerciseWindow, source: &str, view: &serde_json::Value) -> Option<Grader> {
    let snapshot = snapshot_path(window);
    std::fs::create_dir_all(snapshot.parent()?).ok()?;
    std::fs::write(&snapshot, source).ok()?;
    // The two paths as they appear inside the JSON line's strings.
    let quoted = |path: &std::path::Path| {
        let text = serde_json::to_string(&path.display().to_string()).unwrap_or_default();
        text.trim_matches('"').to_string()
    };
    let (copy, original) = (quoted(&snapshot), quoted(&window.file));
    let exe = std::env::current_exe().ok()?;
    let lang = crate::text::value_name(window.lang);
    let hint = clap::ValueEnum::to_possible_value(&window.hint).expect("every hint is named");
    let mut command = Command::new(exe);
    #[cfg(unix)]
    std::os::unix::process::CommandExt::process_group(&mut command, 0);
    let mut child = command
        .arg("check")
        .arg(&snapshot)
        .args([
            "--exercise",
            &window.exercise.number.to_string(),
            "--lang",
            &lang,
            "--hint",
            hint.get_name(),
            "--json",
            "--view",
            &view.to_string(),
        ])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .ok()?;
    let stdout = child.stdout.take()?;
    let (send, receive) = mpsc::channel();
    // Ends when the check ends or is stopped (its stdout closes).
    std::thread::spawn(move || {
        let text = std::io::read_to_string(stdout).unwrap_or_default();
        let _ = send.send(text.replace(&copy, &original));
    });
    Some(Grader {
        child: Mutex::new(child),
        answer: Mutex::new(receive),
    })
}

/// The grader's answer (its `--json` line): the verdict and the diagnosis, also printed for
/// the terminal.
fn read_verdict(mut status: ResMut<ExerciseStatus>, texts: Res<crate::text::Texts>) {
    let Some(text) = status
        .grader
        .as_ref()
        .and_then(|grader| grader.answer.lock().ok()?.try_recv().ok())
    else {
        return;
    };
    // Reaps the check, which has ended.
    status.grader = None;
    status.checking = false;
    let Some(result) = text
        .lines()
        .rev()
        .find_map(|line| serde_json::from_str::<FileResult>(line).ok())
    else {
        return;
    };
    let (file, exercise) = (result.file.as_str(), result.exercise);
    let (cases, done) = (result.cases.len(), result.passed_cases);
    let verdict = if result.timed_out {
        let limit = result.timeout_s.unwrap_or_default();
        texts.fill(text_id!("check.timed_out"), &[&file, &limit])
    } else if let Some(error) = &result.error {
        error.clone()
    } else if result.pass {
        texts.fill(text_id!("check.passed"), &[&file, &exercise, &done])
    } else {
        let line = texts.fill(text_id!("check.failed"), &[&file, &exercise, &done, &cases]);
        match &result.diagnosis {
            Some(diagnosis) => format!("{line}\n{}", diagnosis.message),
            None => line,
        }
    };
    let verdict = match &result.view {
        Some(view) => {
            let id = if view.pass {
                text_id!("exercise.panel.view_passes")
            } else {
                text_id!("exercise.panel.view_fails")
            };
            let share = format!("{:.1}", view.within * 100.0);
            format!("{}\n{verdict}", texts.fill(id, &[&share]))
        }
        None => verdict,
    };
    let passed = result.pass;
    // `exercise list` says how the window's last check went, as after `check`.
    if result.error.is_none() && !result.timed_out {
        super::report::remember_result(&result);
    }
    println!("check: {}", verdict.replace('\n', " "));
    status.verdict = Some((verdict, passed));
}

fn apply_keys(
    mut triggered: MessageReader<Triggered<ExerciseAction>>,
    mut status: ResMut<ExerciseStatus>,
    mut meshes: ResMut<Assets<Mesh>>,
    spheres: Query<&Mesh3d, With<ExerciseView>>,
    mut orbits: Query<&mut CameraOrbit>,
) {
    for Triggered(action) in triggered.read() {
        match *action {
            ExerciseAction::Sphere => {
                status.fine = !status.fine;
                for mesh in &spheres {
                    let _ = meshes.insert(&mesh.0, sphere_mesh(status.fine));
                }
            }
            ExerciseAction::Orbit(sign) => {
                for mut orbit in &mut orbits {
                    orbit.toggle(sign);
                }
            }
        }
    }
}

/// The three views side by side, in the window's top part while an overlay is open.
fn arrange_views(area: Res<CompareArea>, mut cameras: Query<(&ExerciseView, &mut Camera)>) {
    for (view, mut camera) in &mut cameras {
        let Some(size) = camera.physical_target_size() else {
            continue;
        };
        let wanted = third(size, view.0 as u32, *area);
        let same = camera.viewport.as_ref().is_some_and(|v| {
            (v.physical_position, v.physical_size)
                == (wanted.physical_position, wanted.physical_size)
        });
        if !same {
            camera.viewport = Some(wanted);
        }
    }
}
