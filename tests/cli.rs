//! `glint cc` and `glint run` with real programs: whatever names a program asks for, the process
//! maps libglint.so once and no system GL or GLUT; exit statuses come through unchanged.

mod common;

use common::*;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const PROBE: &str = "tests/c/load_probe.c";

/// The probe built as a student would build it without glint: system headers and libraries.
fn probe_built_for_system_gl(dir: &Path) -> PathBuf {
    let program = dir.join("probe");
    succeed(Command::new("gcc").arg(repo().join(PROBE)).arg("-o").arg(&program).args(["-lglut", "-lGLU", "-lGL"]));
    program
}

fn probe_built_with_glint_cc(dir: &Path) -> PathBuf {
    let program = dir.join("probe");
    let mut command = Command::new(glint());
    command.args(["cc", "-Wall", "-Werror"]).arg(repo().join(PROBE)).arg("-o").arg(&program);
    succeed(command.args(["-lglut", "-lGLU", "-lGL"]));
    program
}

fn glint_run(program: &Path, args: &[&str]) -> Output {
    output(Command::new(glint()).args(["run", "--"]).arg(program).args(args))
}

fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Checks the probe's report: GL and GLUT come from glint-lib/, loaded once, and nothing of the
/// system's GL stack is in the process.
fn assert_only_glint_serves_gl(report: &str) {
    for entry in ["glBegin", "glutInit"] {
        let line = report.lines().find(|l| l.starts_with(&format!("{entry} from "))).unwrap_or("");
        assert!(line.contains("/glint-lib/"), "{entry} not from glint:\n{report}");
    }
    let loaded: Vec<&str> = report.lines().filter_map(|l| l.strip_prefix("loaded ")).collect();
    let glint_objects = loaded.iter().filter(|l| l.contains("/glint-lib/")).count();
    assert_eq!(glint_objects, 1, "libglint.so must be mapped exactly once:\n{report}");
    for system in ["libGL.so", "libOpenGL.so", "libglut.so", "libGLX", "libGLdispatch"] {
        let from_system = loaded.iter().any(|l| l.contains(system) && !l.contains("/glint-lib/"));
        assert!(!from_system, "the system's {system} was loaded:\n{report}");
    }
    assert!(report.contains("font handle is the global symbol: yes"), "{report}");
}

#[test]
fn a_program_built_for_the_system_gl_runs_on_glint_alone() {
    let dir = scratch("cli-system-build");
    let program = probe_built_for_system_gl(&dir);
    let out = glint_run(&program, &["7"]);
    assert_eq!(out.status.code(), Some(7), "{}", String::from_utf8_lossy(&out.stderr));
    assert_only_glint_serves_gl(&stdout(&out));
    // The font symbols are taken by copy relocation; a size unlike freeglut's would warn here.
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("different size") && !stderr.contains("version `"), "{stderr}");
}

#[test]
fn a_glint_cc_program_finds_glint_by_itself() {
    let dir = scratch("cli-glint-cc");
    let program = probe_built_with_glint_cc(&dir);
    let direct = output(Command::new(&program).arg("3").env_remove("LD_LIBRARY_PATH"));
    assert_eq!(direct.status.code(), Some(3));
    assert_only_glint_serves_gl(&stdout(&direct));
}

#[test]
fn a_signal_death_becomes_128_plus_the_signal() {
    let dir = scratch("cli-signal");
    let program = probe_built_for_system_gl(&dir);
    assert_eq!(glint_run(&program, &["signal"]).status.code(), Some(128 + libc::SIGTERM));
}

#[test]
fn a_missing_program_is_127() {
    assert_eq!(glint_run(Path::new("/nonexistent/program"), &[]).status.code(), Some(127));
}

#[test]
fn options_reach_the_program_as_environment() {
    let mut command = Command::new(glint());
    command.args(["run", "--out", "frame.png", "--frames", "2", "--driver", "softpipe", "--", "env"]);
    let report = stdout(&succeed(command.env("LD_LIBRARY_PATH", "/previous")));
    let lib_dir = library().with_file_name("glint-lib");
    let expected = [
        format!("LD_LIBRARY_PATH={}:/previous", lib_dir.display()),
        "GLINT_OUT=frame.png".to_string(),
        "GLINT_FRAMES=2".to_string(),
        "GLINT_BACKEND=glint".to_string(),
        "GALLIUM_DRIVER=softpipe".to_string(),
    ];
    for line in expected {
        assert!(report.lines().any(|l| l == line), "{line} not in the program's environment");
    }
}

#[test]
fn a_crash_is_named() {
    let dir = scratch("cli-crash");
    let source = dir.join("crash.c");
    std::fs::write(&source, "int main(void) { *(volatile int *)0 = 1; return 0; }\n").unwrap();
    succeed(Command::new("gcc").arg(&source).arg("-o").arg(dir.join("crash")));
    let out = glint_run(&dir.join("crash"), &[]);
    assert_eq!(out.status.code(), Some(128 + libc::SIGSEGV));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("was killed by signal 11 (SIGSEGV: segmentation fault)"), "{stderr}");
}

#[test]
fn frame_files_glint_cannot_write_are_refused_before_the_program_runs() {
    for out in ["shot.jpg", "/nonexistent/shot.png"] {
        let result = output(Command::new(glint()).args(["run", "--out", out, "--", "true"]));
        assert_eq!(result.status.code(), Some(2), "{out}");
        assert!(String::from_utf8_lossy(&result.stderr).contains(&format!("--out {out}")), "{out}");
    }
}

#[test]
fn help_pages_go_to_stdout_and_a_programs_own_help_flag_to_the_program() {
    let overview = succeed(Command::new(glint()).arg("--help"));
    for command in ["demo", "cc", "run", "diff", "bench", "tradeoff"] {
        assert!(stdout(&overview).lines().any(|l| l.trim_start().starts_with(command)), "{command} not listed");
        let page = stdout(&succeed(Command::new(glint()).args(["help", command])));
        assert!(page.contains(&format!("usage: glint {command}")) && page.contains("example:"), "{page}");
        assert_eq!(stdout(&succeed(Command::new(glint()).args([command, "--help"]))), page);
    }
    let echoed = succeed(Command::new(glint()).args(["run", "--", "printf", "%s\\n", "--help"]));
    assert_eq!(stdout(&echoed), "--help\n");
    assert!(stdout(&succeed(Command::new(glint()).arg("--version"))).starts_with("glint "));
}

#[test]
fn usage_errors_are_2() {
    assert_eq!(output(Command::new(glint()).args(["run", "--frames", "x", "--", "true"])).status.code(), Some(2));
    assert_eq!(output(Command::new(glint()).arg("frobnicate")).status.code(), Some(2));
}
