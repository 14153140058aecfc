use std::process::ExitCode;

use phong_lab::{
    app::{check_gpu, window_app},
    bench_command,
    cli::{self, Command},
    keys_command, render_command,
    scenes::open_scene,
    text::Texts,
};

fn main() -> ExitCode {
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
    // Without a GPU adapter, a command that renders says what to install (exit status 3)
    // instead of letting Bevy's renderer panic. `render` checks its arguments first, and
    // `keys` only prints text.
    let gpu = || {
        check_gpu().map_err(|message| {
            eprintln!("{message}");
            ExitCode::from(3)
        })
    };
    match cli.command {
        Some(Command::Keys(args)) => match keys_command::run(&args) {
            Ok(tables) => {
                print!("{tables}");
                ExitCode::SUCCESS
            }
            Err(message) => {
                eprintln!("{message}");
                ExitCode::from(2)
            }
        },
        Some(Command::Render(args)) => match render_command::run(&args) {
            Ok(_) => ExitCode::SUCCESS,
            Err(error) => {
                eprintln!("{error}");
                ExitCode::from(error.exit_code())
            }
        },
        Some(Command::Bench(args)) => {
            if let Err(code) = gpu() {
                return code;
            }
            match bench_command::run(&args) {
                Ok(line) => {
                    println!("{line}");
                    ExitCode::SUCCESS
                }
                Err(error) => {
                    eprintln!("{error}");
                    ExitCode::from(1)
                }
            }
        }
        None => {
            if let Err(code) = gpu() {
                return code;
            }
            if let Err(message) = check_display() {
                eprintln!("{message}");
                return ExitCode::from(1);
            }
            let mut app = window_app(cli.lighting.settings());
            app.world_mut()
                .resource_mut::<Texts>()
                .set_lang(cli::lang_or_locale(cli.lang));
            if let Err(error) = open_scene(&mut app, &cli.scene) {
                eprintln!("error: invalid value for '--scene': {error}");
                return ExitCode::from(2);
            }
            app.run();
            ExitCode::SUCCESS
        }
    }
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
