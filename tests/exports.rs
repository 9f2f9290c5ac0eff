//! libglint.so exports exactly the entry points its API descriptions declare (src/abi/gl.api,
//! src/glut/glut.api): every GL 1.5 compatibility function with its ARB/EXT names, the GLX and
//! GLUT functions, and the font data symbols with freeglut's size.

mod common;
#[path = "../build/api.rs"]
mod api;

use api::{Api, SectionKind};
use common::*;
use std::collections::BTreeSet;
use std::process::Command;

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
    assert_eq!(extension_names, 34 + 133, "the ARB_multitexture names and the ARB/EXT names of GL 1.1-1.5");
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
