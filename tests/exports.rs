//! libglint.so exports every GL 1.0-1.3 and freeglut entry point, so no program built for them
//! fails to link or load, and the font data symbols with freeglut's size.

mod common;

use common::*;
use std::collections::BTreeSet;
use std::process::Command;

/// Names listed one per line in tools/abi/ (written by tools/gen_unimplemented.py from the
/// system's gl.h and freeglut headers).
fn required(list: &str) -> Vec<String> {
    let text = std::fs::read_to_string(repo().join("tools/abi").join(list)).expect("name list");
    text.lines().map(str::to_string).collect()
}

fn missing_exports(list: &str) -> Vec<String> {
    let exported: BTreeSet<String> = defined_dynamic_symbols(&library()).into_iter().collect();
    required(list).into_iter().filter(|name| !exported.contains(name)).collect()
}

#[test]
fn every_gl_1_3_function_is_exported() {
    assert_eq!(required("gl.txt").len(), 454, "GL 1.0-1.3 + ARB_imaging + ARB_multitexture");
    assert_eq!(missing_exports("gl.txt"), Vec::<String>::new());
}

#[test]
fn every_freeglut_function_is_exported() {
    let names = required("glut.txt");
    for classic in ["glutInit", "glutMainLoop", "glutSolidTeapot", "glutBitmapCharacter", "glutLeaveMainLoop"] {
        assert!(names.iter().any(|n| n == classic), "{classic} missing from tools/abi/glut.txt");
    }
    assert_eq!(missing_exports("glut.txt"), Vec::<String>::new());
}

#[test]
fn font_handles_are_8_byte_data_symbols_like_freeglut() {
    let out = succeed(Command::new("nm").args(["-D", "-S", "--defined-only"]).arg(library()));
    let listing = String::from_utf8_lossy(&out.stdout);
    let fonts = [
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
    for font in fonts {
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
