//! A GLUT program in a real window: started directly under an X server of the test's own
//! (Xvfb), it is sent keys, clicks, a drag, a menu choice and a resize with xdotool, and its
//! printed trace and the window's pixels (read with xwd) must show each reaction; and the
//! robot arm given the same input in a window and headless must show the very same pixels.
//!
//! Needs Xvfb, xdotool and xwd (./run-tests installs them); without Xvfb the test says so and
//! passes without running.

mod common;

use common::*;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{channel, Receiver};
use std::time::{Duration, Instant};

const TITLE: &str = "glint window test";
/// How long any one reaction may take (a debug build on a loaded machine).
const PATIENCE: Duration = Duration::from_secs(8);

/// A child process killed (by its PID) when the test ends, however it ends.
struct Killed(Child);

impl Drop for Killed {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// An X server of one test's own, stopped (by its PID) when the test ends.
struct Xvfb {
    process: Child,
    /// One X server at a time, each stopped before the next starts.
    _turn: std::sync::MutexGuard<'static, ()>,
}

impl Drop for Xvfb {
    /// SIGTERM, so that the server removes its lock file and socket: a server killed outright
    /// leaves them, and one started next on the same display number was seen to refuse its
    /// first client now and then ("Failed to open connection to X server").
    fn drop(&mut self) {
        // SAFETY: a signal to the child this test started and has not yet waited for.
        unsafe { libc::kill(self.process.id() as libc::pid_t, libc::SIGTERM) };
        let started = Instant::now();
        while matches!(self.process.try_wait(), Ok(None)) {
            if started.elapsed() > Duration::from_secs(5) {
                let _ = self.process.kill();
                let _ = self.process.wait();
                return;
            }
            std::thread::sleep(Duration::from_millis(10));
        }
    }
}

static ONE_XVFB_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Starts Xvfb on a display number it picks itself (-displayfd), and returns it with the
/// display's name; None when Xvfb is not installed.
fn start_xvfb() -> Option<(Xvfb, String)> {
    let turn = ONE_XVFB_AT_A_TIME.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    let spawned = Command::new("Xvfb")
        .args(["-displayfd", "1", "-screen", "0", "640x480x24", "-nolisten", "tcp"])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn();
    let mut child = match spawned {
        Ok(child) => child,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return None,
        Err(e) => panic!("cannot start Xvfb: {e}"),
    };
    let mut line = String::new();
    BufReader::new(child.stdout.take().expect("piped")).read_line(&mut line).expect("Xvfb's display number");
    let number: u32 = line.trim().parse().unwrap_or_else(|_| panic!("Xvfb printed {line:?}, not a display number"));
    let xvfb = Xvfb { process: child, _turn: turn };
    let display = format!(":{number}");
    wait_for_first_client(&display);
    Some((xvfb, display))
}

/// Waits until the server has answered a client of the test's own (xdotool): a fresh Xvfb, most
/// often under load, was seen to refuse its first client now and then ("Failed to open
/// connection to X server") although it had printed its display number, and that client must
/// not be the program under test.
fn wait_for_first_client(display: &str) {
    let started = Instant::now();
    loop {
        let probe = Command::new("xdotool").arg("getdisplaygeometry").env("DISPLAY", display).stdout(Stdio::null()).stderr(Stdio::null()).status();
        match probe {
            Ok(status) if status.success() => return,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return,
            _ if started.elapsed() > Duration::from_secs(20) => panic!("Xvfb on {display} accepted no client in 20 s"),
            _ => std::thread::sleep(Duration::from_millis(50)),
        }
    }
}

/// [`start_xvfb`], saying why the test is skipped when there is no Xvfb.
fn start_xvfb_or_say_why() -> Option<(Xvfb, String)> {
    let started = start_xvfb();
    if started.is_none() {
        eprintln!("skipped: Xvfb is not installed (./run-tests installs it), so no window can be tested");
    }
    started
}

/// Runs a tool of the X server's, insisting that it succeeds.
fn x_tool(display: &str, tool: &str, args: &[&str]) -> Vec<u8> {
    let out = Command::new(tool).args(args).env("DISPLAY", display).output();
    let out = out.unwrap_or_else(|e| panic!("cannot run {tool} (./run-tests installs xdotool and x11-apps): {e}"));
    assert!(out.status.success(), "{tool} {args:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    out.stdout
}

fn xdotool(display: &str, args: &[&str]) {
    x_tool(display, "xdotool", args);
}

/// The program's stdout, a line at a time, as it prints them.
struct Trace {
    lines: Receiver<String>,
    seen: Vec<String>,
}

impl Trace {
    fn of(stdout: impl Read + Send + 'static) -> Trace {
        let (send, lines) = channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if send.send(line).is_err() {
                    break;
                }
            }
        });
        Trace { lines, seen: Vec::new() }
    }

    /// Waits for the next lines, which must be `expected` in some order: events that come
    /// together are all delivered before the redisplay they ask for, as freeglut does, so a
    /// key's release may come before or after the frame its press asked for.
    fn expect_in_any_order(&mut self, expected: &[&str]) {
        let start = self.seen.len();
        for want in expected {
            let got = self.lines.recv_timeout(PATIENCE).unwrap_or_else(|_| panic!("waited for {want:?}; the program printed:\n{}", self.seen.join("\n")));
            self.seen.push(got);
        }
        let mut got: Vec<&str> = self.seen[start..].iter().map(String::as_str).collect();
        let mut want = expected.to_vec();
        got.sort_unstable();
        want.sort_unstable();
        assert_eq!(got, want, "the program printed:\n{}", self.seen.join("\n"));
    }

    /// Waits for a line equal to `want`, passing over any others (events the window system
    /// may or may not send on the way, such as the motion of a pointer entering).
    fn wait_for(&mut self, want: &str) {
        loop {
            let got = self.lines.recv_timeout(PATIENCE).unwrap_or_else(|_| panic!("waited for {want:?}; the program printed:\n{}", self.seen.join("\n")));
            self.seen.push(got.clone());
            if got == want {
                return;
            }
        }
    }

    /// Waits for the next lines, which must be `expected`.
    fn expect(&mut self, expected: &[&str]) {
        for want in expected {
            let got = self.lines.recv_timeout(PATIENCE).unwrap_or_else(|_| panic!("waited for {want:?}; the program printed:\n{}", self.seen.join("\n")));
            self.seen.push(got.clone());
            assert_eq!(&got, want, "the program printed:\n{}", self.seen.join("\n"));
        }
    }
}

/// A window's pixels as xwd reads them: 0xRRGGBB, rows top first.
struct Snapshot {
    width: usize,
    height: usize,
    pixels: Vec<u32>,
}

impl Snapshot {
    fn at(&self, x: usize, y: usize) -> u32 {
        self.pixels[y * self.width + x]
    }
}

/// Reads an XWD dump of a TrueColor window (what xwd writes for a 24-bit screen).
fn parse_xwd(data: &[u8]) -> Snapshot {
    let field = |i: usize| u32::from_be_bytes(data[i * 4..i * 4 + 4].try_into().unwrap()) as usize;
    let (header, width, height) = (field(0), field(4), field(5));
    let (little_endian, bits_per_pixel, bytes_per_line) = (field(7) == 0, field(11), field(12));
    let masks = [field(13 + 1), field(13 + 2), field(13 + 3)];
    let colours = field(19);
    assert_eq!(bits_per_pixel, 32, "an XWD of {bits_per_pixel} bits a pixel");
    let image = &data[header + colours * 12..];
    let channel = |value: usize, mask: usize| ((value & mask) >> mask.trailing_zeros()) as u32;
    let mut pixels = Vec::with_capacity(width * height);
    for y in 0..height {
        for x in 0..width {
            let bytes: [u8; 4] = image[y * bytes_per_line + x * 4..][..4].try_into().unwrap();
            let value = if little_endian { u32::from_le_bytes(bytes) } else { u32::from_be_bytes(bytes) } as usize;
            pixels.push(channel(value, masks[0]) << 16 | channel(value, masks[1]) << 8 | channel(value, masks[2]));
        }
    }
    Snapshot { width, height, pixels }
}

fn snapshot(display: &str, window: &str) -> Snapshot {
    parse_xwd(&x_tool(display, "xwd", &["-silent", "-id", window]))
}

/// Takes snapshots until `ready` holds of one, which is returned.
fn snapshot_when(display: &str, window: &str, what: &str, ready: impl Fn(&Snapshot) -> bool) -> Snapshot {
    let started = Instant::now();
    loop {
        let shot = snapshot(display, window);
        if ready(&shot) {
            return shot;
        }
        assert!(started.elapsed() < PATIENCE, "the window never showed {what}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// The window titled `title` of the program `child`, once it is on the screen; when there is
/// none, the failure says what the program printed on stderr.
fn find_window(display: &str, title: &str, child: &mut Killed) -> String {
    let started = Instant::now();
    loop {
        let out = Command::new("xdotool").args(["search", "--name", title]).env("DISPLAY", display).output().expect("xdotool");
        if let Some(id) = String::from_utf8_lossy(&out.stdout).lines().next() {
            return id.to_string();
        }
        let ended = child.0.try_wait().expect("the program's status");
        if ended.is_some() || started.elapsed() > 2 * PATIENCE {
            let _ = child.0.kill();
            let mut stderr = String::new();
            let _ = child.0.stderr.take().map(|mut e| e.read_to_string(&mut stderr));
            panic!("no window named {title:?} appeared (the program: {ended:?}; its stderr: {stderr})");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn build_program(dir: &Path) -> std::path::PathBuf {
    build(&repo().join("tests/c/window_input.c"), dir)
}

/// `source` built with `glint cc` into `dir`.
fn build(source: &Path, dir: &Path) -> std::path::PathBuf {
    library();
    let program = dir.join(source.file_stem().expect("a file name"));
    let mut command = Command::new(glint());
    command.args(["cc", "-Wall", "-Werror"]).arg(source).arg("-o").arg(&program);
    succeed(command.args(["-lglut", "-lGLU", "-lGL"]));
    program
}

/// Starts `program` in a window on `display`.
fn start_windowed(program: &Path, display: &str, dir: &Path) -> Killed {
    start_windowed_with(program, &[], display, dir)
}

fn start_windowed_with(program: &Path, args: &[&str], display: &str, dir: &Path) -> Killed {
    let mut child = Command::new(program);
    child.args(args);
    child.env("DISPLAY", display).env_remove("WAYLAND_DISPLAY").env_remove("GLINT_HEADLESS").env_remove("GLINT_FRAMES");
    Killed(child.current_dir(dir).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("start the program"))
}

const RED: u32 = 0xFF0000;
const GREEN: u32 = 0x00FF00;
const BLUE: u32 = 0x0000FF;

#[test]
fn a_program_run_directly_gets_a_window_that_answers_keys_mouse_menus_and_resizes() {
    let Some((_xvfb, display)) = start_xvfb_or_say_why() else { return };
    let dir = scratch("window-input");
    let program = build_program(&dir);
    let mut child = start_windowed(&program, &display, &dir);
    let mut trace = Trace::of(child.0.stdout.take().expect("piped"));
    trace.expect(&["reshape 200 150", "drew red"]);
    let window = find_window(&display, TITLE, &mut child);
    let shot = snapshot_when(&display, &window, "the first frame", |s| s.at(100, 75) == RED);
    assert_eq!((shot.width, shot.height), (200, 150));

    // Keys go to the focused window, with the pointer's place in it.
    xdotool(&display, &["windowfocus", "--sync", &window]);
    xdotool(&display, &["mousemove", "--window", &window, "--sync", "50", "40"]);
    xdotool(&display, &["key", "g"]);
    trace.expect(&["key 103 50 40 modifiers 0"]);
    trace.expect_in_any_order(&["drew green", "key-up 103 50 40"]);
    snapshot_when(&display, &window, "green after the key g", |s| s.at(100, 75) == GREEN);
    xdotool(&display, &["key", "Left", "ctrl+a"]);
    trace.expect(&["special 100 50 40", "special 114 50 40", "key 1 50 40 modifiers 2", "key-up 1 50 40"]);

    // A click, and a drag: motion while a button is held.
    xdotool(&display, &["click", "1"]);
    trace.expect(&["mouse 0 0 50 40", "mouse 0 1 50 40"]);
    xdotool(&display, &["mousedown", "1", "mousemove", "--window", &window, "--sync", "60", "45", "mouseup", "1"]);
    trace.expect(&["mouse 0 0 50 40", "motion 60 45", "mouse 0 1 60 45"]);

    // The right button's menu, drawn by glint at the pointer: entries 20 pixels high below a
    // 2-pixel border; releasing on the third ("Blue", value 3) chooses it.
    xdotool(&display, &["mousemove", "--window", &window, "--sync", "20", "20", "mousedown", "3"]);
    let open = snapshot_when(&display, &window, "the menu", |s| s.at(24, 80) != GREEN);
    assert_eq!(open.at(100, 120), GREEN, "the menu covers only its box");
    xdotool(&display, &["mousemove", "--window", &window, "--sync", "30", "72", "mouseup", "3"]);
    trace.expect(&["menu 3", "drew blue"]);
    snapshot_when(&display, &window, "blue, the menu gone", |s| s.at(24, 40) == BLUE && s.at(100, 120) == BLUE);

    // A resize: the framebuffer follows and the program draws at the new size.
    xdotool(&display, &["windowsize", &window, "240", "180"]);
    trace.expect(&["reshape 240 180", "drew blue"]);
    let resized = snapshot_when(&display, &window, "the resized frame", |s| s.width == 240 && s.at(235, 175) == BLUE);
    assert_eq!(resized.height, 180);

    xdotool(&display, &["key", "Escape"]);
    trace.expect(&["key 27 30 72 modifiers 0", "bye"]);
    let status = child.0.wait().expect("the program ends");
    let mut stderr = String::new();
    let _ = child.0.stderr.take().expect("piped").read_to_string(&mut stderr);
    assert!(status.success(), "{status}: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!dir.join("window_input.png").exists(), "a windowed run writes no file unless asked");
}

/// `xdotool`'s `--shell` output (`X=10` lines) as numbers.
fn shell_values(display: &str, args: &[&str]) -> std::collections::HashMap<String, i32> {
    let out = String::from_utf8(x_tool(display, "xdotool", args)).expect("text");
    out.lines().filter_map(|l| l.split_once('=')).filter_map(|(k, v)| Some((k.to_string(), v.parse().ok()?))).collect()
}

#[test]
fn full_screen_the_cursor_and_a_warped_pointer_reach_the_window_system() {
    let Some((_xvfb, display)) = start_xvfb_or_say_why() else { return };
    let dir = scratch("window-screen");
    let program = build_program(&dir);
    let mut child = start_windowed_with(&program, &["screen"], &display, &dir);
    let mut trace = Trace::of(child.0.stdout.take().expect("piped"));
    trace.expect(&["reshape 200 150", "drew red"]);
    let window = find_window(&display, TITLE, &mut child);
    xdotool(&display, &["windowfocus", "--sync", &window]);
    xdotool(&display, &["mousemove", "--window", &window, "--sync", "50", "40"]);
    trace.wait_for("passive 50 40");

    // The pointer moves on the screen, and the program hears of it as of any motion.
    xdotool(&display, &["key", "w"]);
    trace.wait_for("passive 10 20");
    let origin = shell_values(&display, &["getwindowgeometry", "--shell", &window]);
    let pointer = shell_values(&display, &["getmouselocation", "--shell"]);
    assert_eq!((pointer["X"] - origin["X"], pointer["Y"] - origin["Y"]), (10, 20), "the pointer on the screen");

    // Full screen fills Xvfb's 640x480 (no window manager: the window is moved and sized),
    // and leaving it gives back the window it was.
    xdotool(&display, &["key", "f"]);
    trace.wait_for("full-screen 1");
    trace.wait_for("reshape 640 480");
    snapshot_when(&display, &window, "the full-screen frame", |s| (s.width, s.height) == (640, 480) && s.at(600, 450) == RED);
    xdotool(&display, &["key", "l"]);
    trace.wait_for("full-screen 0");
    trace.wait_for("reshape 200 150");
    snapshot_when(&display, &window, "the window back at its size", |s| (s.width, s.height) == (200, 150));

    xdotool(&display, &["key", "c"]);
    trace.wait_for("cursor 9");
    xdotool(&display, &["key", "Escape"]);
    trace.wait_for("bye");
    let status = child.0.wait().expect("the program ends");
    let mut stderr = String::new();
    let _ = child.0.stderr.take().expect("piped").read_to_string(&mut stderr);
    assert!(status.success() && !stderr.contains("panicked"), "{status}: {stderr}");
}

#[test]
fn headless_full_screen_takes_the_virtual_screen_and_a_warp_is_a_motion() {
    let dir = scratch("window-screen-headless");
    let program = build_program(&dir);
    std::fs::write(dir.join("screen.input"), "2 motion 50 40\n2 key w\n3 key f\n").unwrap();
    let frame = dir.join("screen.png");
    let mut run = Command::new(glint());
    run.arg("run").arg("--input").arg(dir.join("screen.input")).arg("--frames").arg("3").arg("--out").arg(&frame);
    let out = output(run.arg("--").arg(&program).arg("screen"));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let at = |line: &str| stdout.lines().position(|l| l == line).unwrap_or_else(|| panic!("no {line:?} in:\n{stdout}"));
    assert!(at("passive 10 20") > at("key 119 50 40 modifiers 0"), "the warp's motion follows the key: {stdout}");
    assert!(stdout.contains("full-screen 1\nreshape 1920 1080\ndrew red\n"), "{stdout}");
    let image = glint::image::RgbaImage::load(&frame).expect("the frame");
    assert_eq!((image.width(), image.height()), (1920, 1080));
}

#[test]
fn a_display_that_cannot_be_opened_leaves_the_run_headless_with_one_line() {
    let dir = scratch("window-unreachable");
    let program = build_program(&dir);
    let mut command = Command::new(&program);
    command.env("DISPLAY", ":65001").env_remove("WAYLAND_DISPLAY").env_remove("GLINT_HEADLESS").env_remove("GLINT_FRAMES");
    let out = output(command.env("GLINT_OUT", dir.join("frame.png")).current_dir(&dir));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert_eq!(String::from_utf8_lossy(&out.stdout), "reshape 200 150\ndrew red\n", "the headless run of one frame");
    // One line about the display (the frame, red throughout, gets a note of its own).
    let lines: Vec<&str> = stderr.lines().filter(|l| l.contains("window on the display") || l.contains("window system")).collect();
    assert!(lines.len() == 1 && lines[0].contains("cannot open a window") && lines[0].ends_with("running headless"), "{stderr}");
    assert!(dir.join("frame.png").exists(), "the headless frame is written");
}

/// Runs `program` on `display` (a window there) with the system's libraries alone, for at most
/// 30 seconds; its stdout.
fn run_on_display(display: &str, dir: &Path, program: &Path) -> String {
    let mut command = Command::new("timeout");
    command.arg("30").arg(program).current_dir(dir).env("DISPLAY", display);
    for variable in ["WAYLAND_DISPLAY", "GLINT_HEADLESS", "GLINT_FRAMES", "LD_LIBRARY_PATH", "LD_PRELOAD"] {
        command.env_remove(variable);
    }
    let out = output(&mut command);
    assert!(out.status.success(), "{program:?}: {}\n{}", out.status, String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// freeglut's loop order, measured on freeglut itself: c_tests/glut_loop_order.c built against
/// the system's freeglut prints, in a window, the trace its .expected holds (which glint's
/// headless runs give, tests/c_tests.rs), and so does glint's build of it in a window.
#[test]
fn the_main_loop_runs_timers_redisplays_and_idle_in_freeglut_order_as_freeglut_does() {
    let Some((_xvfb, display)) = start_xvfb_or_say_why() else { return };
    let dir = scratch("window-loop-order");
    let source = repo().join("c_tests/glut_loop_order.c");
    let expected = std::fs::read_to_string(repo().join("c_tests/glut_loop_order.expected")).expect("the expected trace");
    let with_freeglut = dir.join("with_freeglut");
    succeed(Command::new("gcc").arg(&source).arg("-o").arg(&with_freeglut).args(["-lglut", "-lGL"]));
    assert_eq!(run_on_display(&display, &dir, &with_freeglut), expected, "freeglut's own order");
    library();
    let with_glint = dir.join("with_glint");
    succeed(Command::new(glint()).arg("cc").arg(&source).arg("-o").arg(&with_glint).args(["-lglut", "-lGL"]));
    assert_eq!(run_on_display(&display, &dir, &with_glint), expected, "glint in a window");
}

/// The input both runs of the robot get: the shoulder and elbow keys, the base turned with and
/// without shift, a left-button drag that turns the view, and three notches of the wheel.
const ROBOT_SCRIPT: &str = concat!(
    "2 key s\n3 key s\n4 key s\n5 key e\n6 key e\n7 key E\n8 special LEFT\n9 special shift+LEFT\n",
    "10 mouse down left 100 100\n11 motion 130 115\n12 mouse up left 130 115\n",
    "13 wheel up 130 115\n14 wheel up 130 115\n15 wheel down 130 115\n",
);

/// The same input sent to the window with xdotool.
fn send_robot_input(display: &str, window: &str) {
    xdotool(display, &["windowfocus", "--sync", window]);
    xdotool(display, &["mousemove", "--window", window, "--sync", "100", "100"]);
    xdotool(display, &["key", "s", "s", "s", "e", "e", "E", "Left", "shift+Left"]);
    xdotool(display, &["mousedown", "1", "mousemove", "--window", window, "--sync", "130", "115", "mouseup", "1"]);
    // Each click is one notch, as in freeglut (winit 0.30 alone reports two: WheelButtons).
    xdotool(display, &["click", "4", "click", "4", "click", "5"]);
}

/// The two paths GLUT has, a real window and a headless run, show the same pixels: the Red
/// Book's robot arm (c_tests/glut_input_robot.c), lit and depth-tested, given the same keys,
/// drag and wheel through xdotool in a window and through an input script headless.
#[test]
fn a_window_shows_exactly_the_frame_a_headless_run_of_the_same_input_writes() {
    let Some((_xvfb, display)) = start_xvfb_or_say_why() else { return };
    let dir = scratch("window-equals-headless");
    let program = build(&repo().join("c_tests/glut_input_robot.c"), &dir);
    std::fs::write(dir.join("robot.input"), ROBOT_SCRIPT).expect("write the script");
    let headless = dir.join("headless.png");
    let mut run = Command::new(glint());
    run.arg("run").arg("--input").arg(dir.join("robot.input")).arg("--out").arg(&headless);
    succeed(run.arg("--").arg(&program).current_dir(&dir).env_remove("DISPLAY").env_remove("WAYLAND_DISPLAY"));
    let headless = glint::image::RgbaImage::load(&headless).expect("the headless frame");

    let mut child = start_windowed(&program, &display, &dir);
    let window = find_window(&display, "glut_input_robot", &mut child);
    let first = snapshot_when(&display, &window, "the first frame", |s| s.at(160, 120) != 0);
    assert_eq!((first.width, first.height), (headless.width() as usize, headless.height() as usize));
    assert!(first.pixels.iter().zip(headless.pixels()).any(|(&p, [r, ..])| (p >> 16) as u8 != r), "the input moves the arm");
    send_robot_input(&display, &window);
    wait_for_pixels(&display, &window, &headless, &dir.join("window.png"));
}

/// Takes snapshots until one has exactly the pixels of `expected`; else saves the last one at
/// `save` and fails with how far it is off.
fn wait_for_pixels(display: &str, window: &str, expected: &glint::image::RgbaImage, save: &Path) {
    let wanted: Vec<u32> = expected.pixels().map(|[r, g, b, _]| (r as u32) << 16 | (g as u32) << 8 | b as u32).collect();
    let started = Instant::now();
    loop {
        let shot = snapshot(display, window);
        if shot.pixels == wanted {
            return;
        }
        if started.elapsed() > PATIENCE {
            let mut image = glint::image::RgbaImage::new(shot.width as u32, shot.height as u32);
            for (i, &p) in shot.pixels.iter().enumerate() {
                let (x, y) = ((i % shot.width) as u32, (i / shot.width) as u32);
                image.set_pixel(x, y, [(p >> 16) as u8, (p >> 8) as u8, p as u8, 255]);
            }
            image.save(save).expect("save the window's pixels");
            let off = shot.pixels.iter().zip(&wanted).filter(|(a, b)| a != b).count();
            panic!("the window never showed the headless frame: {off} of {} pixels differ (the window's: {save:?})", wanted.len());
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}
