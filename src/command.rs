//! The whole command line for any app: [`main_with`] is `phong-lab`'s `main`, with the plugins
//! of an outside game or exercise added to every app it builds.

use std::process::ExitCode;

use bevy::{app::Plugins, prelude::*};

use crate::{
    app::{check_gpu, window_app},
    bench_command,
    cli::{self, Cli, Command},
    keys_command, render_command,
    scenes::open_scene,
    text::Texts,
};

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
    let cli = match cli::parse() {
        Ok(cli) => cli,
        Err(error) if error.use_stderr() => {
            // One line naming the argument; clap's usage hint would bury it.
            let message = error.to_string();
            eprintln!(
                "{}",
                message.lines().next().unwrap_or("error: bad arguments")
            );
            return ExitCode::from(2);
        }
        Err(help_or_version) => {
            let _ = help_or_version.print();
            return ExitCode::SUCCESS;
        }
    };
    if matches!(cli.command, Some(Command::Render(_) | Command::Bench(_))) {
        crate::headless::no_display_to_select();
    }
    match cli.command {
        Some(Command::Keys(args)) => report(
            keys_command::run(&args, &extend)
                .map(|tables| print!("{tables}"))
                .map_err(|message| (message, 2)),
        ),
        Some(Command::Render(args)) => match render_command::run(&args, &extend) {
            Ok(_) => ExitCode::SUCCESS,
            Err(error) => {
                eprintln!("{error}");
                ExitCode::from(error.exit_code())
            }
        },
        Some(Command::Bench(args)) => report(gpu().and_then(|_| {
            let line = bench_command::run(&args, &extend).map_err(|e| (e, 1))?;
            println!("{line}");
            Ok(())
        })),
        None => report(open_window(cli, &extend)),
    }
}

/// The exit status of a command that printed what it had to: 0, or the error's line and its
/// status.
fn report(result: Result<(), (String, u8)>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err((message, code)) => {
            eprintln!("{message}");
            ExitCode::from(code)
        }
    }
}

/// Without a GPU adapter, a command that renders says what to install (exit status 3) instead
/// of letting Bevy's renderer panic.
fn gpu() -> Result<wgpu::AdapterInfo, (String, u8)> {
    check_gpu().map_err(|message| (message, 3))
}

/// The window on `--scene`, in `--lang`, with the lighting switches of the command line.
fn open_window(cli: Cli, extend: &dyn Fn(&mut App)) -> Result<(), (String, u8)> {
    cli::check_scene(&cli.scene, extend).map_err(|message| (message, 2))?;
    let adapter = gpu()?;
    check_display().map_err(|message| (message, 1))?;
    if let Some(notice) = crate::app::software_adapter_notice(&adapter) {
        eprintln!("{notice}");
    }
    let mut app = window_app(cli.lighting.settings());
    extend(&mut app);
    app.world_mut()
        .resource_mut::<Texts>()
        .set_lang(cli::lang_or_locale(cli.lang));
    open_scene(&mut app, &cli.scene).map_err(|error| (cli::scene_error(error), 2))?;
    app.run();
    Ok(())
}

/// winit panics without a display; say what to do instead.
fn check_display() -> Result<(), String> {
    let unix_like = cfg!(all(unix, not(target_os = "macos")));
    let has_display = ["DISPLAY", "WAYLAND_DISPLAY"]
        .iter()
        .any(|name| std::env::var_os(name).is_some_and(|v| !v.is_empty()));
    if unix_like && !has_display {
        return Err(
            "error: no display to open the window on (DISPLAY and WAYLAND_DISPLAY are unset); \
                    run it in a desktop session, under `xvfb-run`, or render without a window: \
                    phong-lab render --help"
                .into(),
        );
    }
    Ok(())
}
