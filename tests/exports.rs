//! libglint.so exports every entry point its API descriptions declare (src/glut/glut.api, and
//! every GL 1.0-1.3 function), nothing of GLUT's they do not, and the font data symbols with
//! freeglut's size.

mod common;
#[path = "../build/api.rs"]
mod api;

use common::*;
use std::collections::BTreeSet;
use std::process::Command;

/// Names listed one per line in tools/abi/ (written by tools/gen_unimplemented.py from the
/// system's gl.h).
fn required(list: &str) -> Vec<String> {
    let text = std::fs::read_to_string(repo().join("tools/abi").join(list)).expect("name list");
    text.lines().map(str::to_string).collect()
}

fn exported() -> BTreeSet<String> {
    defined_dynamic_symbols(&library()).into_iter().collect()
}

fn described(file: &str) -> Vec<String> {
    let text = std::fs::read_to_string(repo().join(file)).expect("description");
    let api = api::parse(file, &text).unwrap_or_else(|e| panic!("{e}"));
    api.entries.iter().map(|e| e.name.clone()).collect()
}

#[test]
fn every_gl_1_3_function_is_exported() {
    let exported = exported();
    let names = required("gl.txt");
    assert_eq!(names.len(), 454, "GL 1.0-1.3 + ARB_imaging + ARB_multitexture");
    let missing: Vec<&String> = names.iter().filter(|name| !exported.contains(*name)).collect();
    assert_eq!(missing, Vec::<&String>::new());
}

#[test]
fn exactly_the_described_glut_functions_are_exported() {
    let names = described("src/glut/glut.api");
    for classic in ["glutInit", "glutMainLoop", "glutSolidTeapot", "glutBitmapCharacter", "glutLeaveMainLoop"] {
        assert!(names.iter().any(|n| n == classic), "{classic} missing from src/glut/glut.api");
    }
    let described: BTreeSet<String> = names.into_iter().chain(FONTS.iter().map(|f| f.to_string())).collect();
    let exported: BTreeSet<String> = exported().into_iter().filter(|s| s.starts_with("glut")).collect();
    assert_eq!(exported.difference(&described).collect::<Vec<_>>(), Vec::<&String>::new(), "exported but not described");
    assert_eq!(described.difference(&exported).collect::<Vec<_>>(), Vec::<&String>::new(), "described but not exported");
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

#[test]
fn generated_stubs_are_up_to_date() {
    let mut command = Command::new("python3");
    command.arg(repo().join("tools/gen_unimplemented.py")).arg("--check");
    let out = output(&mut command);
    assert!(
        out.status.success(),
        "run `python3 tools/gen_unimplemented.py`:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}
