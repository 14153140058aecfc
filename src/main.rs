//! `phong-lab`: the command line with the built-in scenes only (an outside game calls
//! [`phong_lab::main_with`] with its own plugins).

fn main() -> std::process::ExitCode {
    phong_lab::main_with(())
}
