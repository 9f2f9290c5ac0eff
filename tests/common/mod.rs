//! Helpers shared by the integration tests that build and run C programs.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub fn repo() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

pub fn glint() -> &'static Path {
    Path::new(env!("CARGO_BIN_EXE_glint"))
}

/// target/<profile>/, where cargo puts the glint executable and libglint.so.
pub fn cargo_output_dir() -> PathBuf {
    glint().parent().expect("glint has a directory").to_path_buf()
}

/// target/<profile>/libglint.so, made this build's library first.
///
/// `cargo test` rebuilds the library as target/<profile>/deps/libglint.so but only `cargo build`
/// copies it up to target/<profile>/; without this, a test could inspect whatever libglint the
/// last `cargo build` left.
pub fn library() -> PathBuf {
    let built = cargo_output_dir().join("deps/libglint.so");
    let uplifted = cargo_output_dir().join("libglint.so");
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    match (modified(&built), modified(&uplifted)) {
        (Some(b), Some(u)) if b <= u => {}
        (Some(_), _) => {
            // Copy, then rename: other test processes may be loading the library right now. The
            // name is the thread's own, as other tests of this process may be copying too.
            let copier = format!("{}.{:?}", std::process::id(), std::thread::current().id());
            let partial = cargo_output_dir().join(format!("libglint.so.{copier}.partial").replace(['(', ')'], ""));
            std::fs::copy(&built, &partial).expect("copy libglint.so");
            std::fs::rename(&partial, &uplifted).expect("replace libglint.so");
        }
        (None, Some(_)) => {}
        (None, None) => panic!("libglint.so is not built in {}", cargo_output_dir().display()),
    }
    uplifted
}

/// A fresh scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

/// Runs `command`, panicking with its output if it cannot start.
pub fn output(command: &mut Command) -> Output {
    command.output().unwrap_or_else(|e| panic!("cannot run {command:?}: {e}"))
}

/// Runs `command` and insists that it succeeds.
pub fn succeed(command: &mut Command) -> Output {
    let out = output(command);
    assert!(
        out.status.success(),
        "{command:?} failed with {}:\n{}{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The dynamic symbols a shared object defines.
pub fn defined_dynamic_symbols(object: &Path) -> Vec<String> {
    let out = succeed(Command::new("nm").args(["-D", "--defined-only"]).arg(object));
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|line| line.split_whitespace().nth(2).map(str::to_string))
        .collect()
}
