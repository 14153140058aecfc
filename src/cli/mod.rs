//! The whole command line for any app: [`main_with`] is `phong-lab`'s `main`, with the plugins
//! of an outside game or exercise added to every app it builds.
//!
//! One file a subcommand (`render`, `keys`, `bench`), the arguments in `args`, their value
//! parsers in `parse`; every failure is one [`CliError`]: the line to print and the exit status.

mod animation;
mod args;
mod bench;
mod check;
mod check_worker;
mod exercise;
mod gradescope;
mod keys;
mod parse;
mod probe_options;
mod render;
mod report;

pub(crate) use args::{Cli, Command};

use std::process::ExitCode;

use bevy::{app::Plugins, prelude::*};

use crate::{
    app::{check_gpu, window_app},
    material::{AutoRenderScale, RenderScale},
    scenes::{SceneRegistry, open_scene},
    text::Texts,
};

/// What went wrong: the one line to print (it starts with `error:`) and the process's exit
/// status — 2 for a person's mistake, 1 for a command that failed, 3 for no GPU.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct CliError {
    /// The line for stderr.
    pub line: String,
    /// The exit status.
    pub code: u8,
}

impl CliError {
    /// A bad argument: nothing was done (exit status 2).
    pub fn bad_argument(line: impl Into<String>) -> Self {
        Self {
            line: line.into(),
            code: 2,
        }
    }

    /// The command itself failed (exit status 1).
    pub fn failed(line: impl Into<String>) -> Self {
        Self {
            line: line.into(),
            code: 1,
        }
    }

    /// There is no GPU adapter to render with (exit status 3).
    pub fn no_gpu(line: impl Into<String>) -> Self {
        Self {
            line: line.into(),
            code: 3,
        }
    }
}

impl std::fmt::Display for CliError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.line)
    }
}

/// Runs the `phong-lab` command line with `plugins` added to every app it builds, and returns
/// the process's exit status. An outside crate's `main` is one line:
///
/// ```no_run
/// fn my_scene(app: &mut bevy::prelude::App) { /* add_scene, add_scene_keys, systems … */ }
///
/// fn main() -> std::process::ExitCode {
///     phong_lab::main_with(my_scene)
/// }
/// ```
///
/// Its scenes then get what the built-in ones have: the window (`--scene NAME`, `--lang`,
/// `Tab` through the built-in scenes and its own), `render --scene NAME --keys … --state F`
/// (with the fields of its `add_scene_report`), `keys` and `bench`. `plugins` is anything
/// [`App::add_plugins`] takes that can be cloned, such as a plugin function or a tuple of them;
/// `phong-lab` itself is `main_with(())`. Call it first in `main`, before starting threads: a
/// headless command sets one environment variable for the Vulkan driver (see
/// [`HeadlessApp::new`](crate::headless::HeadlessApp::new)).
pub fn main_with<M>(plugins: impl Plugins<M> + Clone) -> ExitCode {
    let extend = move |app: &mut App| {
        app.add_plugins(plugins.clone());
    };
    let cli = match args::parse() {
        Ok(cli) => cli,
        Err(error) if error.use_stderr() => {
            // One line naming the argument; clap's usage hint would bury it.
            // clap's first paragraph, on one line ("…not provided: --keys <SCRIPT>").
            let message = error.to_string();
            let first: Vec<&str> = message
                .lines()
                .take_while(|line| !line.trim().is_empty())
                .map(str::trim)
                .collect();
            let line = match first.join(" ") {
                line if line.is_empty() => "error: bad arguments".to_string(),
                line => line,
            };
            eprintln!("{line}");
            return ExitCode::from(2);
        }
        Err(help_or_version) => {
            let _ = help_or_version.print();
            return ExitCode::SUCCESS;
        }
    };
    if matches!(
        cli.command,
        Some(Command::Render(_) | Command::Bench(_) | Command::Check(_) | Command::Report(_))
    ) {
        crate::headless::no_display_to_select();
    }
    let result = match cli.command {
        Some(Command::Keys(args)) => keys::run(&args, &extend).map(|tables| print!("{tables}")),
        Some(Command::Render(args)) => render::run(&args, &extend).map(|_| ()),
        Some(Command::Bench(args)) => {
            let line = gpu().and_then(|adapter| bench::run(&args, adapter.device_type, &extend));
            line.map(|line| println!("{line}"))
        }
        Some(Command::Check(args)) => check::run(&args, &extend),
        Some(Command::Report(args)) => report::run(&args),
        Some(Command::Exercise(args)) => exercise::run(&args, &extend),
        None => open_window(cli, &extend),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            // A command that printed its own lines (check) fails with no line of its own.
            if !error.line.is_empty() {
                eprintln!("{error}");
            }
            ExitCode::from(error.code)
        }
    }
}

/// Without a GPU adapter, a command that renders says what to install (exit status 3) instead
/// of letting Bevy's renderer panic.
fn gpu() -> Result<wgpu::AdapterInfo, CliError> {
    check_gpu().map_err(CliError::no_gpu)
}

/// The window on `--scene`, in `--lang`, with the lighting switches of the command line.
fn open_window(cli: Cli, extend: &dyn Fn(&mut App)) -> Result<(), CliError> {
    check_scene(&cli.scene, extend)?;
    let formula = formula_plugin(cli.lighting.formula.as_deref())?;
    let adapter = gpu()?;
    check_display()?;
    let chosen = cli.render_scale.0.map(RenderScale);
    let mut app = window_app(cli.lighting.settings());
    start_render_scale(&mut app, &adapter, chosen);
    extend(&mut app);
    if let Some(formula) = formula {
        app.add_plugins(formula);
    }
    app.world_mut()
        .resource_mut::<Texts>()
        .set_lang(args::lang_or_locale(cli.lang));
    open_scene(&mut app, &cli.scene).map_err(scene_error)?;
    app.run();
    Ok(())
}

/// The window's render scale at start: `chosen`, or the automatic one for the adapter (which
/// then follows the window's size); on a software renderer, a line that says which.
fn start_render_scale(app: &mut App, adapter: &wgpu::AdapterInfo, chosen: Option<RenderScale>) {
    let auto = AutoRenderScale::new(chosen.is_none(), adapter.device_type);
    let scale = chosen.unwrap_or_else(|| auto.scale(crate::app::WINDOW_SIZE));
    if let Some(notice) = crate::app::software_adapter_notice(adapter, scale) {
        eprintln!("{notice}");
    }
    app.insert_resource(scale).insert_resource(auto);
}

/// The window in exercise mode on `file`, for `exercise`.
fn open_exercise_window(
    exercise: &'static crate::exercise::Exercise,
    file: std::path::PathBuf,
    lang: crate::text::Lang,
    hint: crate::exercise::repair::Hint,
    extend: &dyn Fn(&mut App),
) -> Result<(), CliError> {
    crate::exercise::student_file::read_student_file(&file, exercise.stage)
        .map_err(CliError::bad_argument)?;
    let adapter = gpu()?;
    check_display()?;
    let mut app = window_app(crate::material::LightingSettings::default());
    start_render_scale(&mut app, &adapter, None);
    extend(&mut app);
    app.world_mut().resource_mut::<Texts>().set_lang(lang);
    let window = crate::exercise::window::ExerciseWindow {
        exercise,
        file,
        lang,
        graded: true,
        hint,
    };
    app.add_plugins(crate::exercise::window::plugin(window))
        .insert_state(crate::exercise::window::SCENE);
    app.run();
    Ok(())
}

/// `--formula FILE`'s plugin, the file checked first: a bad one is its one line (exit status 2).
fn formula_plugin(
    path: Option<&std::path::Path>,
) -> Result<Option<impl Fn(&mut App) + Send + Sync + 'static>, CliError> {
    let Some(path) = path else {
        return Ok(None);
    };
    let exercise =
        crate::exercise::scene_formula::check_formula_file(path).map_err(CliError::bad_argument)?;
    let path = path.to_path_buf();
    Ok(Some(crate::exercise::scene_formula::plugin(
        exercise, path, true,
    )))
}

/// winit panics without a display; say what to do instead.
fn check_display() -> Result<(), CliError> {
    let unix_like = cfg!(all(unix, not(target_os = "macos")));
    let has_display = ["DISPLAY", "WAYLAND_DISPLAY"]
        .iter()
        .any(|name| std::env::var_os(name).is_some_and(|v| !v.is_empty()));
    if unix_like && !has_display {
        return Err(CliError::failed(
            "error: no display to open the window on (DISPLAY and WAYLAND_DISPLAY are unset); \
                    run it in a desktop session, under `xvfb-run`, or render without a window: \
                    phong-lab render --help",
        ));
    }
    Ok(())
}

/// Whether `name` is a scene of the app `extend` makes, asked of an app that renders nothing,
/// so that a mistyped name costs no GPU set-up.
fn check_scene(name: &str, extend: &dyn Fn(&mut App)) -> Result<(), CliError> {
    let app = crate::headless::HeadlessApp::simulation(|app| {
        app.add_plugins(crate::PhongLabPlugin);
        extend(app);
    });
    app.world()
        .resource::<SceneRegistry>()
        .find(name)
        .map(|_| ())
        .map_err(scene_error)
}

/// The one line for a `--scene` that names no scene (`error` says which there are).
fn scene_error(error: impl std::fmt::Display) -> CliError {
    CliError::bad_argument(format!("error: invalid value for '--scene': {error}"))
}
