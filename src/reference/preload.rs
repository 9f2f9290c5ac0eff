//! libglint's load-time constructor: under `GLINT_BACKEND=osmesa`, restart the program with
//! libOSMesa preloaded, so that every gl* symbol in the process resolves to OSMesa.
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

use super::osmesa::OSMESA_SONAME;
use super::{BackendKind, BACKEND_VAR};
use std::ffi::{c_void, CString};

/// Set across the restart; its presence means "libOSMesa should be preloaded by now".
const RESTART_MARKER_VAR: &str = "GLINT_OSMESA_RESTARTED";
/// The program's own `LD_PRELOAD` across the restart (absent when it had none).
const ORIGINAL_PRELOAD_VAR: &str = "GLINT_ORIGINAL_LD_PRELOAD";

/// The message, and exit status, when OSMesa is asked for but cannot be loaded.
pub const MISSING_OSMESA_MESSAGE: &str = "glint: the OSMesa backend needs libOSMesa (install libosmesa6-dev)";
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
    let step = decide(
        true,
        !running_inside_main_executable(),
        osmesa_in_global_scope(),
        std::env::var_os(RESTART_MARKER_VAR).is_some(),
    );
    match step {
        Step::Nothing | Step::AlreadyPreloaded => {}
        Step::RestoreEnvironment => restore_environment(),
        Step::Restart => {
            if !osmesa_loadable() {
                exit_with(MISSING_OSMESA_MESSAGE);
            }
            let error = restart_with_osmesa_preloaded();
            exit_with(&format!("glint: cannot restart the program with libOSMesa preloaded: {error}"));
        }
        Step::PreloadFailed => exit_with(&format!(
            "glint: {} could not be preloaded (see the loader's message above)",
            OSMESA_SONAME.to_string_lossy()
        )),
    }
}

/// The same code is linked into the `glint` executable and test binaries, where it must stay
/// inert: only libglint, loaded as the program's libGL, restarts the program.
fn running_inside_main_executable() -> bool {
    // SAFETY: dladdr only reads the loader's tables; AT_PHDR lies in the main executable.
    unsafe {
        let mut ours: libc::Dl_info = std::mem::zeroed();
        let mut main: libc::Dl_info = std::mem::zeroed();
        let main_phdr = libc::getauxval(libc::AT_PHDR) as *const c_void;
        libc::dladdr(on_library_load as *const c_void, &mut ours) != 0
            && libc::dladdr(main_phdr, &mut main) != 0
            && ours.dli_fbase == main.dli_fbase
    }
}

fn osmesa_in_global_scope() -> bool {
    // SAFETY: dlsym on RTLD_DEFAULT with a valid C string.
    !unsafe { libc::dlsym(libc::RTLD_DEFAULT, c"OSMesaCreateContextExt".as_ptr()) }.is_null()
}

/// Whether the loader can find libOSMesa (and everything it needs).
fn osmesa_loadable() -> bool {
    // SAFETY: dlopen with a valid C string. The copy stays loaded until the exec replaces us.
    !unsafe { libc::dlopen(OSMESA_SONAME.as_ptr(), libc::RTLD_LAZY | libc::RTLD_LOCAL) }.is_null()
}

/// Re-executes the program with libOSMesa first in `LD_PRELOAD`; returns only on failure.
fn restart_with_osmesa_preloaded() -> String {
    let argv = match program_arguments() {
        Ok(argv) => argv,
        Err(error) => return error,
    };
    let soname = OSMESA_SONAME.to_string_lossy();
    let preload = match std::env::var_os("LD_PRELOAD") {
        Some(original) => {
            std::env::set_var(ORIGINAL_PRELOAD_VAR, &original);
            format!("{}:{}", soname, original.to_string_lossy())
        }
        None => soname.into_owned(),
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
    fn test_binaries_count_as_main_executables() {
        assert!(running_inside_main_executable());
    }

    #[test]
    fn cmdline_splits_into_arguments() {
        let args = split_cmdline(b"./prog\0-x\0\0last\0");
        let args: Vec<&[u8]> = args.iter().map(|a| a.as_bytes()).collect();
        assert_eq!(args, [&b"./prog"[..], b"-x", b"", b"last"]);
        assert!(split_cmdline(b"").is_empty());
    }
}
