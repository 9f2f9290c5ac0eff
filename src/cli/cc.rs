//! `glint cc`: the system C compiler, pointed at glint's headers and library.
//!
//! `glint cc prog.c -o prog -lglut -lGLU -lGL` runs `cc` (or $CC) with every flag the user gave,
//! plus `-I` glint's include directory; the GL, GLUT and OSMesa libraries (-lGL, -lglut,
//! -lfreeglut, -lOpenGL, -lOSMesa) all become one `-lGL` found in glint-lib/, an rpath to glint-lib/ makes the program
//! find glint at run time, and -lGLU stays the system's (it calls GL through glint too; it is
//! added when the user did not name it).

use super::libdir;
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
    let lib_dir = match libdir::lib_dir() {
        Ok(dir) => dir,
        Err(e) => {
            eprintln!("glint cc: {e}");
            return 2;
        }
    };
    // $CC may carry words of its own ("ccache gcc", "gcc -m64").
    let cc = std::env::var("CC").ok().filter(|cc| !cc.trim().is_empty()).unwrap_or_else(|| "cc".to_string());
    let mut words = cc.split_whitespace();
    let compiler = words.next().unwrap_or("cc");
    let mut command = Command::new(compiler);
    command.args(words).args(compiler_args(args, &include_dir(), &lib_dir));
    super::run_to_exit_code(&mut command, compiler)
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

/// The compiler's arguments for the user's `args`.
pub fn compiler_args(args: &[String], include: &Path, lib_dir: &Path) -> Vec<String> {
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
        out.extend([format!("-Wl,-rpath,{lib_dir}"), "-Wl,--disable-new-dtags".to_string(), "-lm".to_string()]);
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
        compiler_args(&args(list), Path::new("/inc"), Path::new("/t/glint-lib"))
    }

    const LINK_TAIL: [&str; 3] = ["-Wl,-rpath,/t/glint-lib", "-Wl,--disable-new-dtags", "-lm"];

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
}
