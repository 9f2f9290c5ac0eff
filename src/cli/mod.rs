//! The `glint` command's subcommands.

pub mod bench;
pub mod cc;
pub mod diff;
pub mod libdir;
pub mod plot;
pub mod run;
pub mod tradeoff;
pub mod tradeoff_scene;

use std::process::Command;

/// Runs `command` to its end and turns its status into this process's exit code: the child's
/// own code, or 128 + the signal number if a signal ended it (as a shell reports it).
pub fn run_to_exit_code(command: &mut Command, name: &str) -> i32 {
    use std::os::unix::process::ExitStatusExt;
    match command.status() {
        Ok(status) => status.code().or_else(|| status.signal().map(|s| 128 + s)).unwrap_or(1),
        Err(e) => {
            eprintln!("glint: cannot run {name}: {e}");
            if e.kind() == std::io::ErrorKind::NotFound {
                127
            } else {
                126
            }
        }
    }
}
