//! `glint cc`: the system C compiler, pointed at glint's headers and library.
//!
//! `glint cc prog.c -o prog -lglut -lGLU -lGL` runs `cc` (or $CC) with every flag the user gave,
//! plus `-I` glint's include directory; the GL, GLUT and OSMesa libraries (-lGL, -lglut,
//! -lfreeglut, -lOpenGL, -lOSMesa) all become one `-lGL` found in glint-lib/, and -lGLU stays the
//! system's (it calls GL through glint too; it is added when the user did not name it).
//!
//! The program finds glint at run time through an rpath: an installed glint's directory
//! (`glint install`), or, for a glint run from its clone, the clone's glint-lib/ relative to the
//! program (`$ORIGIN/...`, which holds when the clone moves with the program inside it) and then
//! its absolute path (which holds when the program moves alone). `glint cc --print-flags` prints
//! the flags for a Makefile of one's own, with the absolute rpath.

use super::libdir;
use super::paths::relative_path;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The libraries glint stands in for, as `-l` names.
const GLINT_LIBRARIES: [&str; 5] = ["GL", "glut", "freeglut", "OpenGL", "OSMesa"];

/// Entry point of `glint cc ARGS...`; returns the process exit code.
pub fn main(args: &[String]) -> i32 {
    if args.is_empty() {
        eprintln!("glint cc: no source to compile\n{}", super::help::usage("cc"));
        return 2;
    }
    let lib_dir = match libdir::lib_dir().and_then(|dir| dir.canonicalize().map_err(|e| format!("{}: {e}", dir.display()))) {
        Ok(dir) => dir,
        Err(e) => {
            eprintln!("glint cc: {e}");
            return 2;
        }
    };
    if args == ["--print-flags"] {
        println!("{}", compiler_args(&[], &include_dir(), &lib_dir, &[lib_dir.display().to_string()]).join(" "));
        return 0;
    }
    // $CC may carry words of its own ("ccache gcc", "gcc -m64").
    let cc = std::env::var("CC").ok().filter(|cc| !cc.trim().is_empty()).unwrap_or_else(|| "cc".to_string());
    let mut words = cc.split_whitespace();
    let compiler = words.next().unwrap_or("cc");
    let mut command = Command::new(compiler);
    command.args(words).args(compiler_args(args, &include_dir(), &lib_dir, &run_path(args, &lib_dir)));
    super::run_to_exit_code(&mut command, compiler)
}

/// Where the program `args` build looks for glint at run time, first to last (module docs).
fn run_path(args: &[String], lib_dir: &Path) -> Vec<String> {
    let absolute = lib_dir.display().to_string();
    if libdir::is_installed(lib_dir) {
        return vec![absolute];
    }
    let program_dir = std::path::absolute(output_file(args)).ok().and_then(|file| file.parent()?.canonicalize().ok());
    match program_dir {
        Some(dir) => vec![format!("$ORIGIN/{}", relative_path(lib_dir, &dir)), absolute],
        None => vec![absolute],
    }
}

/// The file the compiler writes: `-o FILE`, `-oFILE`, else a.out.
fn output_file(args: &[String]) -> PathBuf {
    let mut output = PathBuf::from("a.out");
    let mut rest = args.iter();
    while let Some(arg) = rest.next() {
        match arg.strip_prefix("-o") {
            Some("") => output = rest.next().map(PathBuf::from).unwrap_or(output),
            Some(file) => output = PathBuf::from(file),
            None => {}
        }
    }
    output
}

/// glint's headers: $GLINT_INCLUDE, an installed `<prefix>/include/glint` beside
/// `<prefix>/bin/glint`, or the source tree's include/.
pub fn include_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("GLINT_INCLUDE") {
        return PathBuf::from(dir);
    }
    let installed = std::env::current_exe()
        .ok()
        .and_then(|exe| exe.parent().map(|bin| bin.join("../include/glint")))
        .filter(|dir| dir.join("GL/gl.h").is_file());
    installed.unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("include"))
}

/// The compiler's arguments for the user's `args`; a program that is linked gets `run_path`
/// as its rpath.
pub fn compiler_args(args: &[String], include: &Path, lib_dir: &Path, run_path: &[String]) -> Vec<String> {
    let lib_dir = lib_dir.display().to_string();
    let mut out = vec![format!("-I{}", include.display())];
    let mut linked_glint = false;
    let mut i = 0;
    while i < args.len() {
        let (library, used) = library_flag(&args[i], args.get(i + 1));
        match library {
            Some(name) if GLINT_LIBRARIES.contains(&name) => {
                if !linked_glint {
                    out.extend([format!("-L{lib_dir}"), "-lGL".to_string()]);
                    linked_glint = true;
                }
            }
            _ => out.extend(args[i..i + used].iter().cloned()),
        }
        i += used;
    }
    if links(args) {
        if !linked_glint {
            out.extend([format!("-L{lib_dir}"), "-lGL".to_string()]);
        }
        // GLUT programs nearly always call GLU; `glint cc prog.c -o prog` links it like GL.
        if !args.iter().any(|a| a == "-lGLU") {
            out.push("-lGLU".to_string());
        }
        // DT_RPATH rather than DT_RUNPATH: it also serves the libraries' own needs (libGLU's
        // libOpenGL.so.0), which a RUNPATH would leave to the system's search.
        out.extend([format!("-Wl,-rpath,{}", run_path.join(":")), "-Wl,--disable-new-dtags".to_string(), "-lm".to_string()]);
    }
    out
}

/// Reads `-lNAME` or `-l NAME` at `arg`: the library name, if any, and how many arguments it took.
fn library_flag<'a>(arg: &'a str, next: Option<&'a String>) -> (Option<&'a str>, usize) {
    match arg.strip_prefix("-l") {
        Some("") => match next {
            Some(name) => (Some(name.as_str()), 2),
            None => (None, 1),
        },
        Some(name) => (Some(name), 1),
        None => (None, 1),
    }
}

/// Whether the compiler will link (not only preprocess, compile or assemble).
fn links(args: &[String]) -> bool {
    !args.iter().any(|a| matches!(a.as_str(), "-c" | "-S" | "-E" | "-M" | "-MM" | "-fsyntax-only"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    fn run(list: &[&str]) -> Vec<String> {
        compiler_args(&args(list), Path::new("/inc"), Path::new("/t/glint-lib"), &args(&["$ORIGIN/../t/glint-lib", "/t/glint-lib"]))
    }

    const LINK_TAIL: [&str; 3] = ["-Wl,-rpath,$ORIGIN/../t/glint-lib:/t/glint-lib", "-Wl,--disable-new-dtags", "-lm"];

    #[test]
    fn gl_and_glut_become_one_glint_and_glu_stays() {
        let mut want = args(&["-I/inc", "p.c", "-o", "p", "-L/t/glint-lib", "-lGL", "-lGLU", "-O2"]);
        want.extend(args(&LINK_TAIL));
        assert_eq!(run(&["p.c", "-o", "p", "-lglut", "-lGLU", "-lGL", "-O2", "-l", "OpenGL", "-lfreeglut", "-lOSMesa"]), want);
    }

    #[test]
    fn a_program_without_gl_flags_still_links_glint() {
        let mut want = args(&["-I/inc", "p.c", "-L/t/glint-lib", "-lGL", "-lGLU"]);
        want.extend(args(&LINK_TAIL));
        assert_eq!(run(&["p.c"]), want);
    }

    #[test]
    fn compiling_only_adds_no_link_flags() {
        assert_eq!(run(&["-c", "p.c", "-o", "p.o"]), args(&["-I/inc", "-c", "p.c", "-o", "p.o"]));
    }

    #[test]
    fn other_libraries_and_a_trailing_dash_l_pass_through() {
        let got = run(&["-c", "p.c", "-lpng", "-l"]);
        assert_eq!(got, args(&["-I/inc", "-c", "p.c", "-lpng", "-l"]));
    }

    #[test]
    fn the_output_file() {
        assert_eq!(output_file(&args(&["p.c", "-o", "bin/p", "-lGL"])), PathBuf::from("bin/p"));
        assert_eq!(output_file(&args(&["-obin/q", "p.c"])), PathBuf::from("bin/q"));
        assert_eq!(output_file(&args(&["p.c"])), PathBuf::from("a.out"));
    }

    #[test]
    fn a_clone_s_glint_is_found_relative_to_the_program_then_where_it_is() {
        let dir = std::env::temp_dir().join(format!("glint-cc-rpath-{}", std::process::id()));
        let lib_dir = dir.join("clone/target/debug/glint-lib");
        std::fs::create_dir_all(&lib_dir).unwrap();
        std::fs::create_dir_all(dir.join("clone/course")).unwrap();
        let lib_dir = lib_dir.canonicalize().unwrap();
        let program = dir.join("clone/course/spin").display().to_string();
        let found = run_path(&args(&["spin.c", "-o", &program]), &lib_dir);
        assert_eq!(found, [format!("$ORIGIN/../target/debug/glint-lib"), lib_dir.display().to_string()]);
        let installed = Path::new("/opt/glint/lib/glint/glint-lib");
        assert_eq!(run_path(&args(&["spin.c", "-o", &program]), installed), ["/opt/glint/lib/glint/glint-lib"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
