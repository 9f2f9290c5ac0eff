//! glint's headers: they compile as course code uses them, together with the system's glu.h
//! and glext.h and with GLEW's glew.h, they declare exactly what libglint.so exports, and every
//! declaration agrees with Mesa's gl.h and glext.h.

mod common;

use common::*;
use std::collections::BTreeSet;
use std::process::Command;

const SAMPLE: &str = "tests/c/header_sample.c";
const GLEW_SAMPLE: &str = "tests/c/header_glew_sample.c";

fn compile(sample: &str, compiler: &str, flags: &[&str]) {
    let name = std::path::Path::new(sample).file_stem().and_then(|s| s.to_str()).unwrap_or("sample");
    let object = scratch(&format!("headers-{name}-{compiler}-{}", flags.join("").replace(['-', '='], "")));
    let mut command = Command::new(compiler);
    command.args(["-Wall", "-Werror"]).args(flags).arg("-I").arg(repo().join("include"));
    command.arg("-c").arg(repo().join(sample)).arg("-o").arg(object.join("sample.o"));
    succeed(&mut command);
}

fn compile_sample(compiler: &str, flags: &[&str]) {
    compile(SAMPLE, compiler, flags)
}

#[test]
fn sample_compiles_as_c_without_warnings() {
    compile_sample("gcc", &[]);
    compile_sample("gcc", &["-Wextra", "-DGL_GLEXT_PROTOTYPES"]);
}

#[test]
fn sample_compiles_as_strict_c89_and_c99() {
    compile_sample("gcc", &["-std=c89", "-pedantic"]);
    compile_sample("gcc", &["-std=c99", "-pedantic", "-Wextra"]);
}

#[test]
fn sample_compiles_as_cpp() {
    compile_sample("g++", &["-x", "c++"]);
    // glext.h then declares every extension function again: each must match gl.h's exactly,
    // or C++ takes the two for overloads of one C function and refuses them.
    compile_sample("g++", &["-x", "c++", "-DGL_GLEXT_PROTOTYPES"]);
}

/// GLEW's glew.h (run-tests installs libglew-dev) replaces gl.h, and glut.h goes on it.
#[test]
fn glut_h_builds_on_glew() {
    compile(GLEW_SAMPLE, "gcc", &["-Wextra"]);
    compile(GLEW_SAMPLE, "g++", &["-x", "c++"]);
}

/// Function names declared in a generated header (`GLAPI ... glFoo(` / `FGAPI ... glutFoo(`).
fn declared_functions(header: &str, prefix: &str) -> BTreeSet<String> {
    let text = std::fs::read_to_string(repo().join(header)).expect("header");
    let mut names = BTreeSet::new();
    let mut in_declaration = false;
    for line in text.lines() {
        if line.starts_with(prefix) {
            in_declaration = true;
        }
        if in_declaration {
            if let Some(before_paren) = line.split('(').next().filter(|_| line.contains('(')) {
                if let Some(name) = before_paren.rsplit(|c: char| !c.is_alphanumeric() && c != '_').next() {
                    names.insert(name.to_string());
                }
                in_declaration = false;
            }
        }
    }
    names
}

/// The exported symbols starting with `prefix` but not with `but_not`.
fn exported(prefix: &str, but_not: &str) -> BTreeSet<String> {
    defined_dynamic_symbols(&library())
        .into_iter()
        .filter(|s| s.starts_with(prefix) && !s.starts_with(but_not))
        .collect()
}

#[test]
fn gl_h_declares_exactly_the_exported_gl_functions() {
    let declared = declared_functions("include/GL/gl.h", "GLAPI");
    // The glX* functions are the system glx.h's to declare.
    let exported: BTreeSet<String> = exported("gl", "glut").into_iter().filter(|s| !s.starts_with("glX")).collect();
    assert_eq!(declared, exported, "include/GL/gl.h is stale: run `cargo build` and commit it");
}

#[test]
fn osmesa_h_declares_exactly_the_exported_osmesa_functions() {
    let declared = declared_functions("include/GL/osmesa.h", "GLAPI");
    assert_eq!(declared, exported("OSMesa", "-"), "include/GL/osmesa.h and src/abi/osmesa.rs disagree");
}

#[test]
fn glut_h_declares_exactly_the_exported_glut_functions() {
    let declared = declared_functions("include/GL/glut.h", "FGAPI");
    let fonts = font_symbols();
    let exported: BTreeSet<String> = exported("glut", "-").difference(&fonts).cloned().collect();
    assert_eq!(declared, exported, "include/GL/glut.h is stale: run `cargo build` and commit it");
}

/// The font data symbols glut.h declares by hand (`extern void *glutStrokeRoman;`).
fn font_symbols() -> BTreeSet<String> {
    let text = std::fs::read_to_string(repo().join("include/GL/glut.h")).expect("glut.h");
    text.lines()
        .filter_map(|l| l.strip_prefix("extern void *"))
        .map(|rest| rest.trim_end_matches(';').to_string())
        .collect()
}

#[test]
fn committed_headers_match_the_build() {
    // build.rs rewrote include/ for this build; a difference from the commit means a header
    // change was not committed. Outside CI, uncommitted work in progress is normal.
    let out = output(Command::new("git").arg("-C").arg(repo()).args(["status", "--porcelain", "--", "include"]));
    let changes = String::from_utf8_lossy(&out.stdout).to_string();
    if std::env::var_os("CI").is_some() {
        assert!(out.status.success(), "git status failed");
        assert!(changes.is_empty(), "generated headers differ from the committed ones:\n{changes}");
    } else if !changes.is_empty() {
        eprintln!("note: include/ has uncommitted changes (commit them with your change):\n{changes}");
    }
}

/// The `PREFIX ... ;` declarations of a system header (up to `end`, if given), comments removed.
fn system_declarations(path: &str, prefix: &str, end: Option<&str>) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let text = &text[..end.and_then(|e| text.find(e)).unwrap_or(text.len())];
    let without_comments = strip_c_comments(text);
    without_comments
        .split(';')
        .filter_map(|segment| segment.rfind(&format!("{prefix} ")).map(|at| &segment[at..]))
        .filter(|declaration| declaration.contains('(') && !declaration.contains(['#', '{', '}']))
        .map(|declaration| format!("{};", declaration.split_whitespace().collect::<Vec<_>>().join(" ")))
        .collect()
}

fn strip_c_comments(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(start) = rest.find("/*") {
        out.push_str(&rest[..start]);
        rest = rest[start..].find("*/").map_or("", |end| &rest[start + end + 2..]);
    }
    out + rest
}

/// Compiles glint's header followed by the system header's own prototypes: any function whose
/// C signature differs from the system's is a conflicting declaration, in C and in C++.
fn assert_prototypes_agree(name: &str, includes: &str, declarations: &[String]) {
    assert!(declarations.len() > 100, "found only {} declarations", declarations.len());
    let dir = scratch(&format!("prototypes-{name}"));
    let source = dir.join(format!("{name}.c"));
    std::fs::write(&source, format!("{includes}\n{}\n", declarations.join("\n"))).expect("write");
    for (compiler, language) in [("gcc", "c"), ("g++", "c++")] {
        let mut command = Command::new(compiler);
        command.args(["-Wall", "-Werror", "-x", language, "-fsyntax-only"]);
        // Mesa spells glLoadTransposeMatrixf's parameter `m[16]`, glint `*m`: the same type, but
        // gcc's -Warray-parameter remarks on the different spelling.
        command.arg("-Wno-array-parameter").arg("-I").arg(repo().join("include"));
        succeed(command.arg(&source));
    }
}

#[test]
fn gl_h_prototypes_agree_with_mesa() {
    let mesa = system_declarations("/usr/include/GL/gl.h", "GLAPI", Some("#endif /* GL_ARB_multitexture */"));
    let wrapped: Vec<String> = std::iter::once("#ifdef __cplusplus\nextern \"C\" {\n#endif".to_string())
        .chain(mesa)
        .chain(std::iter::once("#ifdef __cplusplus\n}\n#endif".to_string()))
        .collect();
    assert_prototypes_agree("gl", "#include <GL/gl.h>", &wrapped);
}

/// glext.h's GL 1.2-1.5 blocks, which glint's gl.h switches off by defining their macros: gl.h
/// declares those functions itself, and must do so with glext.h's C signatures.
#[test]
fn gl_h_prototypes_agree_with_glext_for_gl_1_2_to_1_5() {
    let glext = std::fs::read_to_string("/usr/include/GL/glext.h").expect("glext.h");
    let mut declarations = Vec::new();
    for version in ["GL_VERSION_1_2", "GL_VERSION_1_3", "GL_VERSION_1_4", "GL_VERSION_1_5"] {
        let start = glext.find(&format!("#ifndef {version}\n")).unwrap_or_else(|| panic!("glext.h has no {version} block"));
        let end = start + glext[start..].find(&format!("#endif /* {version} */")).expect("end of block");
        let path = scratch("glext-block").join(format!("{version}.h"));
        std::fs::write(&path, &glext[start..end]).expect("write");
        declarations.extend(system_declarations(path.to_str().expect("path"), "GLAPI", None));
    }
    let wrapped: Vec<String> = std::iter::once("#ifdef __cplusplus\nextern \"C\" {\n#endif".to_string())
        .chain(declarations)
        .chain(std::iter::once("#ifdef __cplusplus\n}\n#endif".to_string()))
        .collect();
    assert_prototypes_agree("glext", "#include <GL/gl.h>", &wrapped);
}

#[test]
fn glut_h_prototypes_agree_with_freeglut() {
    let mut freeglut = system_declarations("/usr/include/GL/freeglut_std.h", "FGAPI", None);
    freeglut.extend(system_declarations("/usr/include/GL/freeglut_ext.h", "FGAPI", None));
    // The Windows-only __glut*WithExit hooks use __cdecl.
    freeglut.retain(|d| !d.contains("__cdecl"));
    let wrapped: Vec<String> = std::iter::once("#ifdef __cplusplus\nextern \"C\" {\n#endif".to_string())
        .chain(freeglut)
        .chain(std::iter::once("#ifdef __cplusplus\n}\n#endif".to_string()))
        .collect();
    assert_prototypes_agree("glut", "#include <GL/glut.h>\n#include <stdarg.h>", &wrapped);
}
