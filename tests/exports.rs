//! libglint.so exports exactly the entry points its API descriptions declare (src/abi/gl.api,
//! src/glut/glut.api): every GL 1.5 compatibility function with its ARB/EXT names, the GLX and
//! GLUT functions, and the font data symbols with freeglut's size.

mod common;
#[path = "../build/api.rs"]
mod api;

use api::{Api, SectionKind};
use common::*;
use std::collections::BTreeSet;
use std::io::Write;
use std::process::{Command, Stdio};

fn described(file: &str) -> Api {
    let text = std::fs::read_to_string(repo().join(file)).expect("description");
    api::parse(file, &text).unwrap_or_else(|e| panic!("{e}"))
}

fn exported(prefix: &str) -> BTreeSet<String> {
    defined_dynamic_symbols(&library()).into_iter().filter(|s| s.starts_with(prefix)).collect()
}

/// The names in `described` but not `exported`, and the other way round: both must be empty.
fn differences(described: &BTreeSet<String>, exported: &BTreeSet<String>) -> (Vec<String>, Vec<String>) {
    (described.difference(exported).cloned().collect(), exported.difference(described).cloned().collect())
}

#[test]
fn exactly_the_described_gl_and_glx_functions_are_exported() {
    let gl = described("src/abi/gl.api");
    let described: BTreeSet<String> = gl.entries.iter().map(|e| e.name.clone()).collect();
    let exported: BTreeSet<String> = exported("gl").into_iter().filter(|s| !s.starts_with("glut")).collect();
    assert_eq!(differences(&described, &exported), (vec![], vec![]), "(described but not exported, exported but not described)");
}

#[test]
fn every_gl_1_5_function_and_its_arb_and_ext_names_are_declared() {
    let gl = described("src/abi/gl.api");
    let in_section = |name: &str| gl.entries.iter().filter(|e| gl.section_of(e).name == name).count();
    // The GL specification's function lists (GL 1.4 names glBlendColor and glBlendEquation,
    // which ARB_imaging has already).
    let sizes = [("GL_VERSION_1_1", 336), ("GL_VERSION_1_2", 4), ("GL_ARB_imaging", 34), ("GL_VERSION_1_3", 46), ("GL_VERSION_1_4", 45), ("GL_VERSION_1_5", 19)];
    for (section, size) in sizes {
        assert_eq!(in_section(section), size, "functions of {section}");
    }
    for name in [
        "glActiveTextureARB", "glGenBuffersARB", "glWindowPos2iARB", "glBlendEquationEXT", "glPolygonOffsetEXT",
        "glPointParameterfvARB", "glMultiTexCoord2fARB", "glVertexPointerEXT", "glGenTexturesEXT", "glXGetProcAddressARB",
    ] {
        assert!(gl.entry(name).is_some(), "{name} is not declared");
    }
    let extension_names = gl.entries.iter().filter(|e| gl.section_of(e).kind == SectionKind::Extension).count();
    // GL_EXT_compiled_vertex_array's two functions and GL_MESA_window_pos's 24, which Mesa's
    // libGL exports too.
    assert_eq!(extension_names, 34 + 133 + 2 + 24, "the ARB_multitexture names, the ARB/EXT names of GL 1.1-1.5 and two extensions");
}

#[test]
fn exactly_the_described_glut_functions_are_exported() {
    let glut = described("src/glut/glut.api");
    for classic in ["glutInit", "glutMainLoop", "glutSolidTeapot", "glutBitmapCharacter", "glutLeaveMainLoop"] {
        assert!(glut.entry(classic).is_some(), "{classic} missing from src/glut/glut.api");
    }
    let names = glut.entries.iter().map(|e| e.name.clone());
    let described: BTreeSet<String> = names.chain(FONTS.iter().map(|f| f.to_string())).collect();
    assert_eq!(differences(&described, &exported("glut")), (vec![], vec![]), "(described but not exported, exported but not described)");
}

/// What tests/c/proc_addresses.c prints for each name given on its stdin: the answers of
/// glXGetProcAddress, glXGetProcAddressARB, OSMesaGetProcAddress and glutGetProcAddress, each
/// `same` (the exported symbol), `null` or `other`, by name.
fn proc_addresses(names: &[String]) -> Vec<(String, String)> {
    let dir = scratch("exports-proc-addresses");
    let program = dir.join("proc_addresses");
    let mut build = Command::new(glint());
    build.args(["cc", "-Wall", "-Werror"]).arg(repo().join("tests/c/proc_addresses.c")).arg("-o").arg(&program);
    succeed(build.args(["-lGL", "-lglut", "-lOSMesa", "-ldl"]));
    let mut run = Command::new(&program);
    for variable in ["LD_LIBRARY_PATH", "LD_PRELOAD", "GLINT_BACKEND"] {
        run.env_remove(variable);
    }
    let mut child = run.stdin(Stdio::piped()).stdout(Stdio::piped()).spawn().expect("run proc_addresses");
    let mut input = child.stdin.take().expect("stdin");
    input.write_all(names.iter().map(|n| format!("{n}\n")).collect::<String>().as_bytes()).expect("write names");
    drop(input);
    let out = child.wait_with_output().expect("proc_addresses output");
    assert!(out.status.success(), "proc_addresses failed: {out:?}");
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    text.lines().filter_map(|l| l.split_once(' ')).map(|(name, answers)| (name.to_string(), answers.to_string())).collect()
}

#[test]
fn every_declared_function_resolves_through_each_get_proc_address() {
    let gl: Vec<String> = described("src/abi/gl.api").entries.into_iter().map(|e| e.name).collect();
    let glut: Vec<String> = described("src/glut/glut.api").entries.into_iter().map(|e| e.name).collect();
    let osmesa: Vec<String> = exported("OSMesa").into_iter().collect();
    let unknown = ["", "glVertex3", "glVertex3fx", "glNotAFunction", "glutNotAFunction", "OSMesaNotAFunction", "glXNotAFunction"];
    let unknown: Vec<String> = unknown.iter().chain(&FONTS).map(|s| s.to_string()).collect();
    let expected = [
        // Every GL table answers every gl* and glX* name, as Mesa's do.
        (&gl, "glX=same glXARB=same osmesa=same glut=same"),
        // GLUT's functions are GLUT's alone; so are OSMesa's.
        (&glut, "glX=null glXARB=null osmesa=null glut=same"),
        (&osmesa, "glX=null glXARB=null osmesa=same glut=null"),
        // No table has a name glint does not export, nor the font handles, which are data.
        (&unknown, "glX=null glXARB=null osmesa=null glut=null"),
    ];
    let names: Vec<String> = expected.iter().flat_map(|(names, _)| names.iter().cloned()).collect();
    let answers = proc_addresses(&names);
    assert_eq!(answers.len(), names.len() + 1, "one line a name, and one for NULL");
    assert!(osmesa.len() >= 13 && gl.len() > 600 && glut.len() > 100, "{} {} {}", osmesa.len(), gl.len(), glut.len());
    let mut wrong = Vec::new();
    let mut lines = answers.iter();
    for (names, answer) in expected {
        for (name, (printed, got)) in names.iter().zip(lines.by_ref()) {
            assert_eq!(name, printed);
            if got != answer {
                wrong.push(format!("{name:?}: {got}, not {answer}"));
            }
        }
    }
    assert_eq!(lines.next().map(|(_, got)| got.as_str()), Some("glX=null osmesa=null glut=null"), "NULL");
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// The font handles, data symbols that glut.api (a list of functions) does not name.
const FONTS: [&str; 9] = [
    "glutStrokeRoman",
    "glutStrokeMonoRoman",
    "glutBitmap9By15",
    "glutBitmap8By13",
    "glutBitmapTimesRoman10",
    "glutBitmapTimesRoman24",
    "glutBitmapHelvetica10",
    "glutBitmapHelvetica12",
    "glutBitmapHelvetica18",
];

#[test]
fn font_handles_are_8_byte_data_symbols_like_freeglut() {
    let out = succeed(Command::new("nm").args(["-D", "-S", "--defined-only"]).arg(library()));
    let listing = String::from_utf8_lossy(&out.stdout);
    for font in FONTS {
        let line = listing.lines().find(|l| l.ends_with(&format!(" {font}")));
        let fields: Vec<&str> = line.unwrap_or_else(|| panic!("{font} not exported")).split_whitespace().collect();
        assert_eq!(fields[1], "0000000000000008", "{font} size");
        assert!(matches!(fields[2], "R" | "D" | "B"), "{font} is not a data symbol: {}", fields[2]);
    }
}

#[test]
fn library_is_named_libgl_so_1() {
    let out = succeed(Command::new("readelf").arg("-d").arg(library()));
    assert!(String::from_utf8_lossy(&out.stdout).contains("Library soname: [libGL.so.1]"));
}
