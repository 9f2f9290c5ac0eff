//! libglint's load-time constructor: under `GLINT_BACKEND=osmesa`, restart the program with
//! Mesa's libOSMesa preloaded (by its full path, as glint-lib/ answers to its name too), so
//! that every gl* symbol in the process resolves to OSMesa.
//!
//! It runs from `.init_array` when the dynamic loader maps libglint, before the program's
//! `main`, so the restart is invisible: nothing has been drawn, printed or read yet. The
//! program is re-executed from /proc/self/exe with its own argv (from /proc/self/cmdline).
//! A marker variable stops a second restart; the restarted process then puts `LD_PRELOAD`
//! back as it was, so the program's own child processes do not inherit OSMesa.
//!
//! With `GLINT_BACKEND` unset or `glint`, it does nothing at all. It is also inert in any
//! executable that links the glint crate statically (the `glint` command, test binaries).
//!
//! Known limit: a program that `dlopen`s libglint late (not linked against it) would be
//! restarted from the beginning at that point; glint's programs link `-lGL` and never do this.

use super::{BackendKind, BACKEND_VAR};
use crate::dynlib::{self, Library};
use std::ffi::{CString, OsStr, OsString};
use std::path::Path;

/// Set across the restart; its presence means "libOSMesa should be preloaded by now".
const RESTART_MARKER_VAR: &str = "GLINT_OSMESA_RESTARTED";
/// The program's own `LD_PRELOAD` across the restart (absent when it had none).
const ORIGINAL_PRELOAD_VAR: &str = "GLINT_ORIGINAL_LD_PRELOAD";

/// The exit status when OSMesa is asked for but cannot be loaded.
const MISSING_OSMESA_STATUS: i32 = 2;

#[used]
#[link_section = ".init_array"]
static PRELOAD_OSMESA_ON_LOAD: extern "C" fn() = on_library_load;

extern "C" fn on_library_load() {
    // Nothing may unwind out of a constructor.
    let _ = std::panic::catch_unwind(preload_osmesa_if_asked);
}

/// What the constructor should do, decided from the environment and the process.
#[derive(Debug, PartialEq, Eq)]
enum Step {
    /// glint renders (or this copy of the code is inside an executable, not libglint).
    Nothing,
    /// OSMesa is in the global scope after our restart: restore the environment.
    RestoreEnvironment,
    /// OSMesa is in the global scope because the user preloaded it.
    AlreadyPreloaded,
    /// Restart with OSMesa preloaded.
    Restart,
    /// We restarted, yet OSMesa is not there: the loader could not preload it.
    PreloadFailed,
}

fn decide(requested: bool, in_library: bool, osmesa_loaded: bool, restarted: bool) -> Step {
    match (requested && in_library, osmesa_loaded, restarted) {
        (false, _, _) => Step::Nothing,
        (true, true, true) => Step::RestoreEnvironment,
        (true, true, false) => Step::AlreadyPreloaded,
        (true, false, false) => Step::Restart,
        (true, false, true) => Step::PreloadFailed,
    }
}

fn preload_osmesa_if_asked() {
    let requested = std::env::var(BACKEND_VAR).ok().as_deref().map(Some).map(BackendKind::parse)
        == Some(Ok(BackendKind::Osmesa));
    if !requested {
        return;
    }
    if dynlib::glint_is_in_main_executable() {
        return;
    }
    let mesa = match dynlib::mesa_osmesa_path() {
        Ok(path) => path,
        Err(e) => exit_with(&format!("glint: the OSMesa backend needs Mesa's libOSMesa: {e}")),
    };
    let step = decide(true, true, Library::already_loaded(&mesa).is_some(), std::env::var_os(RESTART_MARKER_VAR).is_some());
    match step {
        Step::Nothing | Step::AlreadyPreloaded => {}
        Step::RestoreEnvironment => restore_environment(),
        Step::Restart => {
            if let Err(e) = Library::open_private(&mesa) {
                exit_with(&format!("glint: the OSMesa backend needs Mesa's libOSMesa: {e}"));
            }
            let error = restart_with_preloaded(&mesa);
            exit_with(&format!("glint: cannot restart the program with libOSMesa preloaded: {error}"));
        }
        Step::PreloadFailed => {
            exit_with(&format!("glint: {} could not be preloaded (see the loader's message above)", mesa.display()))
        }
    }
}

/// Re-executes the program with `library` first in `LD_PRELOAD`; returns only on failure.
fn restart_with_preloaded(library: &Path) -> String {
    let argv = match program_arguments() {
        Ok(argv) => argv,
        Err(error) => return error,
    };
    let preload = match std::env::var_os("LD_PRELOAD") {
        Some(original) => {
            std::env::set_var(ORIGINAL_PRELOAD_VAR, &original);
            prepend_path(library.as_os_str(), Some(&original))
        }
        None => prepend_path(library.as_os_str(), None),
    };
    std::env::set_var("LD_PRELOAD", preload);
    std::env::set_var(RESTART_MARKER_VAR, "1");

    let mut pointers: Vec<*const libc::c_char> = argv.iter().map(|a| a.as_ptr()).collect();
    pointers.push(std::ptr::null());
    // SAFETY: a null-terminated array of valid C strings that outlive the call; the process
    // environment (just updated) is passed on by execv.
    unsafe { libc::execv(c"/proc/self/exe".as_ptr(), pointers.as_ptr()) };
    std::io::Error::last_os_error().to_string()
}

/// A search list (`LD_PRELOAD`, `LD_LIBRARY_PATH`) with `first` first and `rest` after it,
/// `first` alone when `rest` is unset or empty.
pub fn prepend_path(first: &OsStr, rest: Option<&OsStr>) -> OsString {
    let mut value = first.to_os_string();
    if let Some(rest) = rest.filter(|r| !r.is_empty()) {
        value.push(":");
        value.push(rest);
    }
    value
}

/// The program's argv, exactly as it was started.
fn program_arguments() -> Result<Vec<CString>, String> {
    let cmdline = std::fs::read("/proc/self/cmdline").map_err(|e| format!("/proc/self/cmdline: {e}"))?;
    let argv = split_cmdline(&cmdline);
    if argv.is_empty() {
        return Err("/proc/self/cmdline is empty".to_string());
    }
    Ok(argv)
}

/// Splits /proc/self/cmdline (each argument ends in a NUL) into arguments.
fn split_cmdline(cmdline: &[u8]) -> Vec<CString> {
    let body = cmdline.strip_suffix(b"\0").unwrap_or(cmdline);
    if body.is_empty() && cmdline.is_empty() {
        return Vec::new();
    }
    body.split(|&b| b == 0)
        .map(|arg| CString::new(arg).unwrap_or_default())
        .collect()
}

/// After the restart: put the program's own `LD_PRELOAD` back and drop the marker.
fn restore_environment() {
    match std::env::var_os(ORIGINAL_PRELOAD_VAR) {
        Some(original) => std::env::set_var("LD_PRELOAD", original),
        None => std::env::remove_var("LD_PRELOAD"),
    }
    std::env::remove_var(ORIGINAL_PRELOAD_VAR);
    std::env::remove_var(RESTART_MARKER_VAR);
}

fn exit_with(message: &str) -> ! {
    eprintln!("{message}");
    // SAFETY: _exit ends the process at once; nothing of the program has run yet.
    unsafe { libc::_exit(MISSING_OSMESA_STATUS) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decisions() {
        assert_eq!(decide(false, true, false, false), Step::Nothing);
        assert_eq!(decide(true, false, false, false), Step::Nothing, "inert inside executables");
        assert_eq!(decide(true, true, false, false), Step::Restart);
        assert_eq!(decide(true, true, true, true), Step::RestoreEnvironment);
        assert_eq!(decide(true, true, true, false), Step::AlreadyPreloaded);
        assert_eq!(decide(true, true, false, true), Step::PreloadFailed, "never restarts twice");
    }

    #[test]
    fn cmdline_splits_into_arguments() {
        let args = split_cmdline(b"./prog\0-x\0\0last\0");
        let args: Vec<&[u8]> = args.iter().map(|a| a.as_bytes()).collect();
        assert_eq!(args, [&b"./prog"[..], b"-x", b"", b"last"]);
        assert!(split_cmdline(b"").is_empty());
    }
}
