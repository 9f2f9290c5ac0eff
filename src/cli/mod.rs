//! The `glint` command's subcommands.

pub mod batch;
pub mod bench;
pub mod cc;
pub mod diff;
#[cfg(test)]
mod fake_glint;
pub mod help;
pub mod install;
pub mod libdir;
pub mod paths;
pub mod plot;
pub mod run;
pub mod tradeoff;
pub mod tradeoff_scene;
pub mod tradeoff_textures;

use std::process::Command;

/// Runs `command` to its end and turns its status into this process's exit code: the child's
/// own code, or 128 + the signal number if a signal ended it (as a shell reports it).
pub fn run_to_exit_code(command: &mut Command, name: &str) -> i32 {
    use std::os::unix::process::ExitStatusExt;
    match command.status() {
        Ok(status) => match (status.code(), status.signal()) {
            (Some(code), _) => code,
            (None, Some(signal)) => {
                eprintln!("glint: {name} was killed by {}", signal_name(signal));
                128 + signal
            }
            (None, None) => 1,
        },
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

/// "signal 11 (SIGSEGV: segmentation fault)", as a person reads it.
pub fn signal_name(signal: i32) -> String {
    const NAMES: [&str; 16] = [
        "", "SIGHUP", "SIGINT", "SIGQUIT", "SIGILL", "SIGTRAP", "SIGABRT", "SIGBUS", "SIGFPE", "SIGKILL", "SIGUSR1", "SIGSEGV",
        "SIGUSR2", "SIGPIPE", "SIGALRM", "SIGTERM",
    ];
    // SAFETY: strsignal returns a pointer to a static or thread-local string, read at once.
    let description = unsafe {
        let text = libc::strsignal(signal);
        (!text.is_null()).then(|| std::ffi::CStr::from_ptr(text).to_string_lossy().to_lowercase())
    };
    match (NAMES.get(signal as usize).filter(|n| !n.is_empty()), description) {
        (Some(name), Some(text)) => format!("signal {signal} ({name}: {text})"),
        (Some(name), None) => format!("signal {signal} ({name})"),
        (None, Some(text)) => format!("signal {signal} ({text})"),
        (None, None) => format!("signal {signal}"),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn signals_are_named() {
        assert_eq!(super::signal_name(11), "signal 11 (SIGSEGV: segmentation fault)");
        assert!(super::signal_name(6).starts_with("signal 6 (SIGABRT"));
        assert!(super::signal_name(40).starts_with("signal 40"));
    }
}
