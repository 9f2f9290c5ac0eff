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

/// A GLUT program that draws `body` in its display callback, swaps, and then ends as `ending` says.
fn frame_program(dir: &Path, name: &str, body: &str, ending: &str) -> PathBuf {
    let source = dir.join(format!("{name}.c"));
    let text = format!(
        "#include <GL/glut.h>\n#include <stdio.h>\n#include <stdlib.h>\n\
         static void display(void) {{ glClear(GL_COLOR_BUFFER_BIT); {body} glutSwapBuffers(); {ending} }}\n\
         int main(int argc, char **argv) {{ glutInit(&argc, argv); glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);\n\
         glutCreateWindow(\"{name}\"); glutDisplayFunc(display); printf(\"unflushed output\"); glutMainLoop(); return 0; }}\n"
    );
    std::fs::write(&source, text).unwrap();
    let program = dir.join(name);
    succeed(Command::new(glint()).arg("cc").arg(&source).arg("-o").arg(&program).args(["-lglut", "-lGL"]));
    program
}

#[test]
fn a_frame_that_cannot_be_written_ends_the_run_with_74_and_keeps_the_programs_output() {
    let dir = scratch("cli-unwritable");
    let triangle = "glBegin(GL_TRIANGLES); glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(0, 1); glEnd();";
    for (name, ending) in [("loop_ends", ""), ("exits_itself", "exit(3);")] {
        let program = frame_program(&dir, name, triangle, ending);
        let out = output(Command::new(&program).env("GLINT_HEADLESS", "1").env("GLINT_OUT", "/nonexistent/dir/frame.png"));
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(74), "{name}: {stderr}");
        assert!(stderr.contains("no frame written for window 1") && stderr.contains("exit status 74"), "{name}: {stderr}");
        assert_eq!(stdout(&out), "unflushed output", "{name}");
    }
}

#[test]
fn a_frame_of_one_colour_gets_a_note_and_a_drawn_one_none() {
    let dir = scratch("cli-nothing-drawn");
    let blank = frame_program(&dir, "blank", "", "");
    let out = succeed(Command::new(&blank).env("GLINT_HEADLESS", "1").env("GLINT_OUT", dir.join("blank.png")));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("window 1's frame 1 is one colour throughout (0, 0, 0)"), "{stderr}");
    let drawn = frame_program(&dir, "drawn", "glRectf(-0.5, -0.5, 0.5, 0.5);", "");
    let out = succeed(Command::new(&drawn).env("GLINT_HEADLESS", "1").env("GLINT_OUT", dir.join("drawn.png")));
    assert!(!String::from_utf8_lossy(&out.stderr).contains("one colour"));
}

#[test]
fn help_pages_go_to_stdout_and_a_programs_own_help_flag_to_the_program() {
    let overview = succeed(Command::new(glint()).arg("--help"));
    for command in ["demo", "cc", "run", "diff", "install", "uninstall", "bench", "tradeoff"] {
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

/// The flags `pkg-config --cflags --libs NAMES` gives with only `pkg_config_dir` to search.
fn pkg_config_flags(pkg_config_dir: &Path, names: &[&str]) -> Vec<String> {
    let mut command = Command::new("pkg-config");
    command.env("PKG_CONFIG_PATH", pkg_config_dir).env("PKG_CONFIG_LIBDIR", pkg_config_dir);
    let out = succeed(command.args(["--cflags", "--libs"]).args(names));
    stdout(&out).split_whitespace().map(str::to_string).collect()
}

/// The probe built with plain gcc and `flags`, run directly: it must exit with its argument and
/// take GL and GLUT from the installed glint.
fn build_and_run_probe(dir: &Path, name: &str, flags: &[String], installed_lib: &Path) {
    let program = dir.join(name);
    succeed(Command::new("gcc").arg(repo().join(PROBE)).arg("-o").arg(&program).args(flags));
    let run = output(Command::new(&program).arg("4").env_remove("LD_LIBRARY_PATH"));
    assert_eq!(run.status.code(), Some(4), "{name}: {}", String::from_utf8_lossy(&run.stderr));
    let report = stdout(&run);
    assert_only_glint_serves_gl(&report);
    let from = report.lines().find(|l| l.starts_with("glBegin from ")).unwrap_or("");
    assert!(from.contains(&installed_lib.display().to_string()), "{name}: not the installed glint: {from}");
}

#[test]
fn an_installed_glint_builds_programs_with_pkg_config_alone_and_uninstalls_cleanly() {
    library();
    let dir = scratch("cli-install");
    let prefix = dir.join("prefix");
    let install = succeed(Command::new(glint()).args(["install", "--prefix"]).arg(&prefix));
    assert!(stdout(&install).starts_with(&format!("installed glint {} into {}", env!("CARGO_PKG_VERSION"), prefix.display())));
    let installed_lib = prefix.join("lib/glint/glint-lib");
    for name in ["libGL.so.1", "libglut.so.3", "libOSMesa.so.8"] {
        assert!(installed_lib.join(name).is_file(), "{name}");
    }

    let glint_pc = pkg_config_flags(&prefix.join("lib/pkgconfig"), &["glint"]);
    assert!(glint_pc.contains(&format!("-I{}", prefix.join("include/glint").display())), "{glint_pc:?}");
    build_and_run_probe(&dir, "probe-glint-pc", &glint_pc, &installed_lib);
    // The glint-only directory makes the usual names mean glint, as a Makefile asks for them.
    let mut usual = pkg_config_flags(&prefix.join("lib/glint/pkgconfig"), &["gl", "glut"]);
    usual.push("-lGLU".to_string());
    build_and_run_probe(&dir, "probe-gl-glut-pc", &usual, &installed_lib);

    // The installed glint cc links the installed library, and says how.
    let installed_glint = prefix.join("bin/glint");
    let program = dir.join("probe-installed-cc");
    succeed(Command::new(&installed_glint).arg("cc").arg(repo().join(PROBE)).arg("-o").arg(&program));
    let dynamic = stdout(&succeed(Command::new("readelf").arg("-d").arg(&program)));
    assert!(dynamic.contains(&format!("Library rpath: [{}]", installed_lib.display())), "{dynamic}");
    let flags = stdout(&succeed(Command::new(&installed_glint).args(["cc", "--print-flags"])));
    assert!(flags.contains(&format!("-Wl,-rpath,{} ", installed_lib.display())), "{flags}");

    let uninstall = succeed(Command::new(&installed_glint).args(["uninstall", "--prefix"]).arg(&prefix));
    assert_eq!(stdout(&uninstall), format!("removed glint from {}\n", prefix.display()));
    assert!(!prefix.exists(), "uninstall leaves nothing of what install made");
}

#[test]
fn a_glint_cc_program_inside_the_clone_still_runs_when_the_clone_moves() {
    let library = library();
    let dir = scratch("cli-moving-clone");
    // A clone's build, reduced to what glint cc needs: the executable beside its library.
    let clone = dir.join("clone");
    std::fs::create_dir_all(clone.join("course")).unwrap();
    std::fs::copy(glint(), clone.join("glint")).unwrap();
    std::fs::copy(&library, clone.join("libglint.so")).unwrap();
    let mut build = Command::new(clone.join("glint"));
    succeed(build.arg("cc").arg(repo().join(PROBE)).arg("-o").arg(clone.join("course/probe")));
    let moved = dir.join("moved");
    std::fs::rename(&clone, &moved).unwrap();
    let run = output(Command::new(moved.join("course/probe")).arg("6").env_remove("LD_LIBRARY_PATH"));
    assert_eq!(run.status.code(), Some(6), "{}", String::from_utf8_lossy(&run.stderr));
    let report = stdout(&run);
    let from = report.lines().find_map(|l| l.strip_prefix("glBegin from ")).unwrap_or("");
    let found = Path::new(from).canonicalize().ok();
    assert_eq!(found, moved.join("libglint.so").canonicalize().ok(), "glint not found in the moved clone:\n{report}");
}
