//! Frames as a display shows them, driven by input scripts: tests/c/glut_frames.c run through
//! `glint run --input`, its frames checked pixel by pixel where GLUT decides them (where a
//! click lands, which swap a frame is, what a never-swapped window shows, which file a second
//! window goes to), and bad script lines refused before the program starts.

mod common;

use common::{glint, output, repo, scratch, succeed};
use glint::image::RgbaImage;
use std::path::{Path, PathBuf};
use std::process::Command;

fn build(dir: &Path) -> PathBuf {
    common::library();
    let program = dir.join("glut_frames");
    succeed(Command::new(glint()).arg("cc").arg(repo().join("tests/c/glut_frames.c")).arg("-o").arg(&program));
    program
}

fn load(path: &Path) -> RgbaImage {
    RgbaImage::load(path).unwrap_or_else(|e| panic!("{e}"))
}

/// The pixels of `image` equal to `rgba`, as (x, y) from the top-left corner.
fn pixels_of(image: &RgbaImage, rgba: [u8; 4]) -> Vec<(u32, u32)> {
    (0..image.height()).flat_map(|y| (0..image.width()).map(move |x| (x, y))).filter(|&(x, y)| image.pixel(x, y) == rgba).collect()
}

fn square(x0: u32, y0: u32) -> Vec<(u32, u32)> {
    (y0..y0 + 4).flat_map(|y| (x0..x0 + 4).map(move |x| (x, y))).collect()
}

const WHITE: [u8; 4] = [255, 255, 255, 255];

#[test]
fn clicks_and_keys_from_a_script_land_in_the_frames_they_name() {
    let dir = scratch("glut-frames-marker");
    let program = build(&dir);
    let script = dir.join("input.txt");
    std::fs::write(&script, "2 click left 10 20\n3 key g\n4 click left 50 40\n").unwrap();
    let pattern = dir.join("f-%d.png");
    succeed(Command::new(glint()).arg("run").arg("--input").arg(&script).args(["--every", "1", "--out"]).arg(&pattern).arg("--").arg(&program).arg("marker"));
    let frame = |n: u32| load(&dir.join(format!("f-{n}.png")));
    assert!(!dir.join("f-5.png").exists(), "the run ends at the script's last frame");

    let first = frame(1);
    assert_eq!((first.width(), first.height()), (64, 48));
    assert_eq!(pixels_of(&first, [0, 0, 0, 255]).len(), 64 * 48, "frame 1: black and opaque, though cleared with alpha 0");
    assert_eq!(pixels_of(&frame(2), WHITE), square(10, 20), "frame 2: the click at (10, 20), top-left origin");
    let third = frame(3);
    assert_eq!(pixels_of(&third, WHITE), square(10, 20));
    assert!(matches!(third.pixel(0, 0), [0, 127 | 128, 0, 255]), "frame 3: the key turned it green: {:?}", third.pixel(0, 0));
    let mut both = square(10, 20);
    both.extend(square(50, 40));
    both.sort_by_key(|&(x, y)| (y, x));
    assert_eq!(pixels_of(&frame(4), WHITE), both);
}

#[test]
fn every_swap_of_a_looping_display_is_a_frame_and_the_clock_moves_on() {
    let dir = scratch("glut-frames-loop");
    let program = build(&dir);
    let grey = |frames: Option<&str>| {
        let out = dir.join("loop.png");
        let mut command = Command::new(glint());
        command.arg("run").arg("--out").arg(&out);
        if let Some(n) = frames {
            command.args(["--frames", n]);
        }
        succeed(command.arg("--").arg(&program).arg("loop"));
        load(&out).pixel(5, 5)
    };
    assert_eq!(grey(None), [10, 10, 10, 255], "frame 1 is the first swap");
    assert_eq!(grey(Some("5")), [50, 50, 50, 255], "frame 5 is the fifth swap");
    // 16 virtual ms a frame: after 14 swaps 208 ms have passed, the loop ends and so does the
    // program, with its last swap written.
    assert_eq!(grey(Some("1000")), [140, 140, 140, 255]);
}

#[test]
fn a_double_buffered_window_never_swapped_shows_black_and_says_so() {
    let dir = scratch("glut-frames-never");
    let program = build(&dir);
    let out = dir.join("never.png");
    let run = succeed(Command::new(glint()).arg("run").arg("--out").arg(&out).arg("--").arg(&program).arg("never"));
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(stderr.contains("never called glutSwapBuffers"), "{stderr}");
    let image = load(&out);
    assert_eq!(pixels_of(&image, [0, 0, 0, 255]).len(), 64 * 48, "a display shows nothing of it");
}

#[test]
fn a_single_buffered_window_shows_what_it_flushed() {
    let dir = scratch("glut-frames-single");
    let program = build(&dir);
    let frame = |mode: &str| {
        let out = dir.join(format!("{mode}.png"));
        let run = succeed(Command::new(glint()).arg("run").arg("--out").arg(&out).arg("--").arg(&program).arg(mode));
        (load(&out), String::from_utf8_lossy(&run.stderr).into_owned())
    };
    let (flushed, stderr) = frame("single");
    assert_eq!(pixels_of(&flushed, [255, 0, 0, 255]).len(), 64 * 48, "the square drawn after the last glFlush is not shown: {stderr}");
    assert!(!stderr.contains("without glFlush"), "{stderr}");
    let (unflushed, stderr) = frame("unflushed");
    assert!(stderr.contains("without glFlush or glFinish"), "{stderr}");
    assert_eq!(pixels_of(&unflushed, [0, 0, 0, 255]).len(), 64 * 48, "a display shows nothing of it");
}

#[test]
fn a_second_top_level_window_is_written_to_its_own_file() {
    let dir = scratch("glut-frames-two");
    let program = build(&dir);
    succeed(Command::new(glint()).arg("run").arg("--out").arg(dir.join("two.png")).arg("--").arg(&program).arg("two"));
    let (red, blue) = (load(&dir.join("two.png")), load(&dir.join("two-2.png")));
    assert_eq!((red.width(), red.height(), red.pixel(3, 3)), (40, 30, [255, 0, 0, 255]));
    assert_eq!((blue.width(), blue.height(), blue.pixel(3, 3)), (20, 10, [0, 0, 255, 255]));
}

#[test]
fn glut_main_loop_returns_when_the_last_window_goes_if_asked_to_continue() {
    let dir = scratch("glut-frames-gone");
    let program = build(&dir);
    let out = dir.join("gone.png");
    let run = output(Command::new(glint()).arg("run").arg("--out").arg(&out).arg("--").arg(&program).arg("gone"));
    let said = format!("{}{}", String::from_utf8_lossy(&run.stdout), String::from_utf8_lossy(&run.stderr));
    assert_eq!(run.status.code(), Some(3), "the program's own status after glutMainLoop: {said}");
    assert!(said.contains("glutMainLoop returned"), "{said}");
    let frame = load(&out);
    assert_eq!((frame.width(), frame.height(), frame.pixel(3, 3)), (20, 10, [0, 0, 255, 255]), "the frame it drew before its window went");
}

#[test]
fn bad_script_lines_are_refused_before_the_program_starts() {
    let dir = scratch("glut-frames-bad-script");
    let program = build(&dir);
    let script = dir.join("bad.txt");
    std::fs::write(&script, "2 click left 10 20\n3 press g\n").unwrap();
    let out = dir.join("never-written.png");
    let run = output(Command::new(glint()).arg("run").arg("--input").arg(&script).arg("--out").arg(&out).arg("--").arg(&program).arg("marker"));
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("line 2: unknown event \"press\""), "{stderr}");
    assert!(!out.exists(), "the program did not run");
    // Given straight to the program, the same script ends it before it draws, with the reason.
    let direct = output(Command::new(&program).arg("marker").env("GLINT_INPUT", &script).env("GLINT_OUT", &out));
    assert_eq!(direct.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&direct.stderr).contains("line 2: unknown event"));
    assert!(!out.exists());
}

/// Runs `program` headless with its address space limited to `limit` bytes (when given), as a
/// machine with that much memory would.
fn run_within(program: &Path, args: &[&str], out: &Path, limit: Option<u64>) -> std::process::Output {
    use std::os::unix::process::CommandExt;
    let mut command = Command::new(program);
    command.args(args).env("GLINT_HEADLESS", "1").env("GLINT_OUT", out);
    if let Some(bytes) = limit {
        let rlimit = libc::rlimit { rlim_cur: bytes, rlim_max: bytes };
        // SAFETY: setrlimit is async-signal-safe, and the limit is the child's alone.
        unsafe { command.pre_exec(move || if libc::setrlimit(libc::RLIMIT_AS, &rlimit) == 0 { Ok(()) } else { Err(std::io::Error::last_os_error()) }) };
    }
    output(&mut command)
}

#[test]
fn a_window_glint_cannot_give_ends_the_program_with_one_line_and_status_1() {
    let dir = scratch("glut-frames-size");
    let program = build(&dir);
    let out = dir.join("size.png");
    let larger = run_within(&program, &["size", "100000", "100000"], &out, None);
    let stderr = String::from_utf8_lossy(&larger.stderr);
    assert_eq!(larger.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("glutInitWindowSize(100000, 100000): glint's GLUT opens windows of at most 16384 x 16384 pixels"), "{stderr}");
    // The largest window, on a machine of 1.5 GiB: its 2.25 GiB of pixels cannot be had.
    let no_memory = run_within(&program, &["size", "16384", "16384"], &out, Some(3 << 29));
    let stderr = String::from_utf8_lossy(&no_memory.stderr);
    assert_eq!(no_memory.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("cannot create a glint context: a 16384 x 16384 framebuffer: cannot allocate 2304 MiB"), "{stderr}");
    assert!(!out.exists(), "nothing was drawn");
}

#[test]
fn a_reshape_glint_has_no_memory_for_leaves_the_window_as_it_was() {
    let dir = scratch("glut-frames-grow");
    let program = build(&dir);
    let out = dir.join("grow.png");
    let run = run_within(&program, &["grow", "16384", "16384"], &out, Some(3 << 29));
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{stderr}");
    assert!(stderr.contains("cannot resize window 1: a 16384 x 16384 framebuffer: cannot allocate 2304 MiB"), "{stderr}");
    let frame = load(&out);
    assert_eq!((frame.width(), frame.height()), (64, 48));
    assert_eq!(pixels_of(&frame, [0, 0, 255, 255]).len(), 64 * 48);
}
