use std::process::ExitCode;

use clap::Parser;
use phong_lab::{
    app::window_app,
    cli::{Cli, Command},
    render_command,
};

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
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
    match cli.command {
        Some(Command::Render(args)) => match render_command::run(&args) {
            Ok(_) => ExitCode::SUCCESS,
            Err(error) => {
                eprintln!("{error}");
                ExitCode::from(error.exit_code())
            }
        },
        None => {
            window_app(cli.scene, &cli.lighting).run();
            ExitCode::SUCCESS
        }
    }
}
