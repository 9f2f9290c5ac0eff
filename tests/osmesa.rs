//! glint's OSMesa API (libOSMesa.so.8) against Mesa's own libOSMesa: the C programs of tests/c/
//! are built twice, with `glint cc -lOSMesa` and with gcc against Mesa's library by its path,
//! run, and what they leave in their buffers compared, with softpipe as the reference.

mod common;

use common::*;
use glint::image::diff::{compare, Tolerance};
use glint::image::RgbaImage;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn mesa_library() -> PathBuf {
    glint::dynlib::mesa_osmesa_path().expect("Mesa's libOSMesa.so.8 (Debian: libosmesa6)")
}

/// One program of tests/c/, built against glint and against Mesa.
struct Program {
    glint: PathBuf,
    mesa: PathBuf,
    dir: PathBuf,
}

/// Builds tests/c/NAME.c in a scratch directory of its own for `test`.
fn build(test: &str, name: &str, libraries: &[&str]) -> Program {
    library();
    let dir = scratch(&format!("osmesa-{test}"));
    let source = repo().join("tests/c").join(format!("{name}.c"));
    let (glint_exe, mesa_exe) = (dir.join(format!("{name}-glint")), dir.join(format!("{name}-mesa")));
    let mut with_glint = Command::new(glint());
    with_glint.args(["cc", "-O2", "-Wall", "-Werror"]).arg(&source).arg("-o").arg(&glint_exe).arg("-lOSMesa").args(libraries);
    succeed(&mut with_glint);
    let mut with_mesa = Command::new("gcc");
    with_mesa.args(["-O2", "-Wall", "-Werror"]).arg(&source).arg("-o").arg(&mesa_exe).arg(mesa_library()).args(libraries);
    succeed(&mut with_mesa);
    let needed = String::from_utf8_lossy(&succeed(Command::new("readelf").arg("-d").arg(&mesa_exe)).stdout).into_owned();
    assert!(needed.contains("[libOSMesa.so.8]") && !needed.contains("[libGL.so.1]"), "{needed}");
    Program { glint: glint_exe, mesa: mesa_exe, dir }
}

/// Runs `exe` with nothing steering its libraries: Mesa's build finds Mesa's library in the
/// system's directories, glint's finds glint through its rpath.
fn run(exe: &Path, args: &[&Path]) -> Output {
    let mut command = Command::new(exe);
    command.args(args).env("GALLIUM_DRIVER", "softpipe");
    for variable in ["LD_LIBRARY_PATH", "LD_PRELOAD", "GLINT_BACKEND"] {
        command.env_remove(variable);
    }
    let out = output(&mut command);
    assert!(out.status.success(), "{} failed: {out:?}", exe.display());
    out
}

fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn assert_close(glint: &RgbaImage, mesa: &RgbaImage, what: &str) {
    let comparison = compare(glint, mesa).unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(comparison.is_within(&Tolerance::default()), "{what}: {}", comparison.summary());
}

#[test]
fn two_threads_draw_their_own_scenes_at_once_a_hundred_times() {
    let program = build("threads", "osmesa_threads", &["-lpthread", "-lm", "-ldl"]);
    let images = |side: &str| [program.dir.join(format!("lit-{side}.ppm")), program.dir.join(format!("flat-{side}.ppm"))];
    let [mesa_lit, mesa_flat] = images("mesa");
    let from_mesa = stdout(&run(&program.mesa, &[&mesa_lit, &mesa_flat]));
    assert!(from_mesa.contains("/libOSMesa.so.8\n") && !from_mesa.contains("glint"), "{from_mesa}");
    let (mesa_lit, mesa_flat) = (RgbaImage::load(&mesa_lit).unwrap(), RgbaImage::load(&mesa_flat).unwrap());
    let [lit, flat] = images("glint");
    for run_number in 0..100 {
        let from_glint = stdout(&run(&program.glint, &[&lit, &flat]));
        assert!(from_glint.contains("glint-lib/libGL.so.1"), "{from_glint}");
        assert_close(&RgbaImage::load(&lit).unwrap(), &mesa_lit, &format!("lit scene, run {run_number}"));
        assert_close(&RgbaImage::load(&flat).unwrap(), &mesa_flat, &format!("flat scene, run {run_number}"));
    }
}

/// How a raw buffer of tests/c/osmesa_formats.c is laid out.
#[derive(Clone, Copy)]
enum Raw {
    Bytes([usize; 4], usize),
    Shorts(usize),
    Floats(usize),
    Rgb565,
}

/// A raw buffer of 64 x 48 pixels (rows bottom first) as RGBA8, each channel scaled from the
/// buffer's type by GL's rules (565 kept in its own 5- and 6-bit units, so that "within 1"
/// means one step of the buffer).
fn decode(bytes: &[u8], raw: Raw) -> RgbaImage {
    let (width, height) = (64, 48);
    let mut rgba = Vec::with_capacity(width * height * 4);
    let channel = |values: &[f64], order: &[usize; 4], components: usize| -> [u8; 4] {
        let mut out = [255u8; 4];
        for (c, slot) in out.iter_mut().enumerate().take(components) {
            *slot = (values[order[c]] * 255.0).round().clamp(0.0, 255.0) as u8;
        }
        out
    };
    for pixel in 0..width * height {
        let value = match raw {
            Raw::Bytes(order, n) => {
                let p = &bytes[pixel * n..pixel * n + n];
                let alpha = if n == 4 { p[order[3]] } else { 255 };
                [p[order[0]], p[order[1]], p[order[2]], alpha]
            }
            Raw::Shorts(n) => {
                let values: Vec<f64> = (0..n).map(|c| u16::from_ne_bytes([bytes[(pixel * n + c) * 2], bytes[(pixel * n + c) * 2 + 1]]) as f64 / 65535.0).collect();
                channel(&values, &[0, 1, 2, 3], n)
            }
            Raw::Floats(n) => {
                let values: Vec<f64> = (0..n)
                    .map(|c| {
                        let at = (pixel * n + c) * 4;
                        f32::from_ne_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]) as f64
                    })
                    .collect();
                channel(&values, &[0, 1, 2, 3], n)
            }
            Raw::Rgb565 => {
                let v = u16::from_ne_bytes([bytes[pixel * 2], bytes[pixel * 2 + 1]]);
                [(v >> 11) as u8, ((v >> 5) & 63) as u8, (v & 31) as u8, 255]
            }
        };
        rgba.extend_from_slice(&value);
    }
    RgbaImage::from_bottom_up_rgba(width as u32, height as u32, &rgba).unwrap()
}

/// `image` with every alpha 255, as a buffer without alpha reads.
fn opaque(image: &RgbaImage) -> RgbaImage {
    let mut out = image.clone();
    for y in 0..out.height() {
        for x in 0..out.width() {
            let [r, g, b, _] = out.pixel(x, y);
            out.set_pixel(x, y, [r, g, b, 255]);
        }
    }
    out
}

fn raw(dir: &Path, side: &str, name: &str) -> Vec<u8> {
    std::fs::read(dir.join(side).join(format!("{name}.raw"))).unwrap_or_else(|e| panic!("{side}/{name}.raw: {e}"))
}

#[test]
fn every_format_and_type_leaves_what_mesa_leaves() {
    let program = build("formats", "osmesa_formats", &[]);
    for side in ["glint", "mesa"] {
        let _ = std::fs::remove_dir_all(program.dir.join(side));
        std::fs::create_dir_all(program.dir.join(side)).unwrap();
    }
    let from_glint = stdout(&run(&program.glint, &[&program.dir.join("glint")]));
    let from_mesa = stdout(&run(&program.mesa, &[&program.dir.join("mesa")]));

    // What the OSMesa calls answer is Mesa's, but for BGR: OSMesa 11.2 drew it, gallium
    // refuses it, glint draws it (and it must be RGB with red and blue swapped).
    let bgr = |line: &&str| line.starts_with("bgr-ubyte");
    let lines = |text: &str| -> Vec<String> { text.lines().filter(|l| !bgr(l)).map(str::to_string).collect() };
    assert_eq!(lines(&from_glint), lines(&from_mesa));
    assert!(from_glint.contains("bgr-ubyte made current: 1") && from_mesa.contains("bgr-ubyte made current: 0"));
    for refused in ["rgba-565", "rgb565-ubyte", "rgba-int", "index-ubyte"] {
        assert!(from_glint.contains(&format!("{refused} made current: 0")), "{refused}: {from_glint}");
    }

    let cases = [
        ("rgba-ubyte", Raw::Bytes([0, 1, 2, 3], 4)),
        ("bgra-ubyte", Raw::Bytes([2, 1, 0, 3], 4)),
        ("argb-ubyte", Raw::Bytes([1, 2, 3, 0], 4)),
        ("rgb-ubyte", Raw::Bytes([0, 1, 2, 0], 3)),
        ("rgb565", Raw::Rgb565),
        ("rgba-ushort", Raw::Shorts(4)),
        ("bgra-ushort", Raw::Shorts(4)),
        ("argb-ushort", Raw::Shorts(4)),
        ("rgb-ushort", Raw::Shorts(3)),
        ("rgba-float", Raw::Floats(4)),
        ("bgra-float", Raw::Floats(4)),
        ("argb-float", Raw::Floats(4)),
        ("rgb-float", Raw::Floats(3)),
        ("rgba-y-down", Raw::Bytes([0, 1, 2, 3], 4)),
    ];
    for (name, layout) in cases {
        let (glint, mesa) = (raw(&program.dir, "glint", name), raw(&program.dir, "mesa", name));
        assert_eq!(glint.len(), mesa.len(), "{name}");
        let mesa = if name == "rgb-ushort" {
            // Mesa (softpipe and llvmpipe alike) draws a 16-bit RGB buffer wrongly: left black
            // where it was only cleared, with rows of the hidden quad showing. What Mesa draws
            // in 16-bit RGBA is the reference (see the README).
            opaque(&decode(&raw(&program.dir, "mesa", "rgba-ushort"), Raw::Shorts(4)))
        } else {
            decode(&mesa, layout)
        };
        assert_close(&decode(&glint, layout), &mesa, name);
    }
    let bgr = decode(&raw(&program.dir, "glint", "bgr-ubyte"), Raw::Bytes([2, 1, 0, 0], 3));
    let rgb = decode(&raw(&program.dir, "glint", "rgb-ubyte"), Raw::Bytes([0, 1, 2, 0], 3));
    assert!(compare(&bgr, &rgb).unwrap().is_identical(), "BGR is RGB with red and blue swapped");

    // The row length leaves the 5 pixels after each row as they were; Y down turns the rows.
    let padded = raw(&program.dir, "glint", "rgba-row-length");
    assert_eq!(padded, raw(&program.dir, "mesa", "rgba-row-length"));
    assert!(padded.chunks(69 * 4).all(|row| row[64 * 4..].iter().all(|&b| b == 0x33)));
    let down = decode(&raw(&program.dir, "glint", "rgba-y-down"), Raw::Bytes([0, 1, 2, 3], 4));
    let up = decode(&raw(&program.dir, "glint", "rgba-ubyte"), Raw::Bytes([0, 1, 2, 3], 4));
    assert!(compare(&down.flipped_vertically(), &up).unwrap().is_identical());

    // Depth buffers, in Mesa's layouts: 24 bits and stencil, 16 bits, 24 of 32 bits.
    for name in ["depth-24-8", "depth-16", "depth-32"] {
        assert_eq!(raw(&program.dir, "glint", name), raw(&program.dir, "mesa", name), "{name}");
    }
}

#[test]
fn an_osdemo_style_program_draws_what_it_draws_on_mesa() {
    let program = build("demo", "osmesa_demo", &["-lGLU", "-lm"]);
    for size in [None, Some(("401", "203"))] {
        let (glint_image, mesa_image) = (program.dir.join("glint.ppm"), program.dir.join("mesa.ppm"));
        let args = |image: &Path| -> Vec<PathBuf> {
            let mut args = vec![image.to_path_buf()];
            if let Some((w, h)) = size {
                args.extend([PathBuf::from(w), PathBuf::from(h)]);
            }
            args
        };
        let glint_args = args(&glint_image);
        let mesa_args = args(&mesa_image);
        run(&program.glint, &glint_args.iter().map(PathBuf::as_path).collect::<Vec<_>>());
        run(&program.mesa, &mesa_args.iter().map(PathBuf::as_path).collect::<Vec<_>>());
        assert_close(&RgbaImage::load(&glint_image).unwrap(), &RgbaImage::load(&mesa_image).unwrap(), &format!("osmesa_demo {size:?}"));
    }
}

/// A program built against Mesa's libOSMesa runs on glint under `glint run` and under
/// LD_LIBRARY_PATH=glint-lib, and a program built against glint's runs on Mesa under
/// GLINT_BACKEND=osmesa: whatever the names say, the reference is always Mesa's file.
#[test]
fn the_library_names_lead_where_they_should() {
    let program = build("names", "osmesa_threads", &["-lpthread", "-lm", "-ldl"]);
    let (lit, flat) = (program.dir.join("names-lit.ppm"), program.dir.join("names-flat.ppm"));
    let mut under_glint_run = Command::new(glint());
    under_glint_run.arg("run").arg("--").arg(&program.mesa).arg(&lit).arg(&flat).env_remove("LD_PRELOAD").env_remove("GLINT_BACKEND");
    let out = succeed(&mut under_glint_run);
    assert!(stdout(&out).contains("glint-lib/libOSMesa.so.8"), "{}", stdout(&out));

    let lib_dir = cargo_output_dir().join("glint-lib");
    let mut with_path = Command::new(&program.mesa);
    with_path.arg(&lit).arg(&flat).env("LD_LIBRARY_PATH", &lib_dir).env_remove("LD_PRELOAD").env_remove("GLINT_BACKEND");
    assert!(stdout(&succeed(&mut with_path)).contains("glint-lib/libOSMesa.so.8"));

    // glint's build, with glint-lib first on the path, under the reference backend: Mesa's.
    let mut reference = Command::new(&program.glint);
    reference.arg(&lit).arg(&flat).env("LD_LIBRARY_PATH", &lib_dir).env("GLINT_BACKEND", "osmesa").env("GALLIUM_DRIVER", "softpipe").env_remove("LD_PRELOAD");
    let from_reference = stdout(&succeed(&mut reference));
    assert!(!from_reference.contains("glint-lib"), "{from_reference}");
    assert!(from_reference.contains("libOSMesa.so.8"), "{from_reference}");
}

/// Names declared in include/GL/osmesa.h (`GLAPI ... GLAPIENTRY OSMesaFoo(`).
fn declared() -> BTreeSet<String> {
    let header = std::fs::read_to_string(repo().join("include/GL/osmesa.h")).unwrap();
    header
        .lines()
        .filter(|l| l.starts_with("GLAPI "))
        .filter_map(|l| l.split('(').next()?.rsplit(' ').next().map(str::to_string))
        .collect()
}

#[test]
fn the_header_declares_what_the_library_exports() {
    let exported: BTreeSet<String> = defined_dynamic_symbols(&library()).into_iter().filter(|s| s.starts_with("OSMesa")).collect();
    assert_eq!(declared(), exported);
    let sample = scratch("osmesa-header").join("sample.c");
    std::fs::write(&sample, "#include <GL/osmesa.h>\nint main(void) { return OSMesaGetCurrentContext() != 0; }\n").unwrap();
    for flags in [&["-std=c89", "-pedantic"][..], &["-x", "c++"][..]] {
        let mut command = Command::new(if flags[0] == "-x" { "g++" } else { "gcc" });
        command.args(["-Wall", "-Werror", "-fsyntax-only"]).args(flags).arg("-I").arg(repo().join("include")).arg(&sample);
        succeed(&mut command);
    }
}
