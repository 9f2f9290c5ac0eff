//! The lecture's program, built the classic way against the system's Mesa and freeglut
//! (`gcc ... -lglut -lGLU -lGL`), runs unchanged under `glint run` and writes the same image as
//! the same source built with `glint cc`; and `glint diff` of the unchanged binary is within
//! the suite's default tolerance of OSMesa softpipe.

mod common;

use common::*;
use std::process::Command;

const LECTURE: &str = "examples_c/lecture_shading.c";

#[test]
fn a_plain_gcc_lecture_binary_renders_unchanged_and_matches_mesa() {
    let dir = scratch("lecture-plain-gcc");
    let plain = dir.join("lecture_plain");
    succeed(Command::new("gcc").arg(repo().join(LECTURE)).arg("-o").arg(&plain).args(["-lglut", "-lGLU", "-lGL", "-lm"]));
    let built = dir.join("lecture_glint");
    succeed(Command::new(glint()).arg("cc").arg(repo().join(LECTURE)).arg("-o").arg(&built));

    let plain_png = dir.join("plain.png");
    succeed(Command::new(glint()).args(["run", "--out"]).arg(&plain_png).arg("--").arg(&plain));
    // A glint cc program finds glint by itself: no wrapper, just the output variable.
    let built_png = dir.join("built.png");
    succeed(Command::new(&built).env("GLINT_OUT", &built_png));
    let a = glint::image::RgbaImage::load(&plain_png).expect("plain gcc frame");
    let b = glint::image::RgbaImage::load(&built_png).expect("glint cc frame");
    assert_eq!(a, b, "the unchanged binary and the glint cc build drew different frames");

    let diff = succeed(Command::new(glint()).args(["diff", "--out-dir"]).arg(dir.join("diff")).arg("--").arg(&plain));
    let summary = String::from_utf8_lossy(&diff.stdout);
    println!("{summary}");
    assert!(summary.contains("within1"), "{summary}");
}
