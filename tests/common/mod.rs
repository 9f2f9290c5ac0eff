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

/// target/<profile>/libglint.so, built beside the glint executable.
pub fn library() -> PathBuf {
    glint().with_file_name("libglint.so")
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
