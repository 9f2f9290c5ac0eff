//! Fuzzing glint's C ABI in-process: random sequences of exported gl* calls (and GLUT's, with
//! and without windows) with random arguments — NaN, infinities, huge, tiny,
//! negative and zero values, enums next to the valid ones, null pointers, correctly sized
//! buffers — called through the `extern "C"` functions exactly as a C program would call them.
//!
//! After every burst of calls the harness checks what a user would see:
//! - no panic: none escaped (that would abort the test binary) and none was caught at the C
//!   boundary either (`glint::abi::dispatch::caught_panics`; a caught panic is still a bug);
//! - no hang: a watchdog fails the test when one call takes longer than [`HANG_LIMIT`];
//! - glGetError only ever returns one of GL's error codes;
//! - no buffer overrun: every output buffer has a guard zone after the size GL allows;
//! - the depth buffer holds only 24-bit values, and a known clean draw after resetting the
//!   state gives exactly the pixels and depths it gives on a fresh context, so no NaN or
//!   infinity from the poisoned calls survives in any state.
//!
//! Beyond immediate mode, the calls reach display lists (nested, recursive, compiled around any
//! other call), pixel rectangles (glDrawPixels and glBitmap read from buffers that end at a
//! page no one may read, glCopyPixels and glReadPixels up to INT_MAX, any zoom), selection and
//! feedback into buffers of every size, evaluators, the accumulation buffer and client arrays
//! with real pointers; in one test also GLUT's windows, callbacks, menus, input and main loop
//! (tests/fuzz/windows.rs), in another two threads at once, each on its own context. A separate
//! test pins the peak memory of long primitives.
//!
//! The run is seeded and deterministic. `GLINT_FUZZ_CALLS=N` sets the number of calls (default
//! [`DEFAULT_CALLS`], a few seconds), `GLINT_FUZZ_SEED=S` the seed, and `GLINT_FUZZ_TRACE=1`
//! prints every call on stderr (to find the call that aborted a run).

include!("fuzz/calls.rs");

use std::sync::atomic::AtomicBool;
use std::sync::Mutex;

const DEFAULT_CALLS: u64 = 300_000;
const DEFAULT_SEED: u64 = 0x9E37_79B9_7F4A_7C15;
/// The longest any single call may take before the run counts as hung.
const HANG_LIMIT: Duration = Duration::from_secs(20);
/// Random calls between two clean-draw checks, at most.
const MAX_BURST: u64 = 400;

/// The panic messages caught at the C boundary (the hook sees them before catch_unwind does).
fn record_panic_messages() -> Arc<Mutex<Vec<String>>> {
    let messages = Arc::new(Mutex::new(Vec::new()));
    let sink = messages.clone();
    let print = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if let Ok(mut m) = sink.lock() {
            m.push(info.to_string());
        }
        print(info);
    }));
    messages
}

fn setting(name: &str, default: u64) -> u64 {
    std::env::var(name).ok().and_then(|v| v.trim().parse().ok()).unwrap_or(default)
}

/// Runs `calls` random calls from `seed` with the given reach, checking after every burst.
fn fuzz(seed: u64, calls: u64, progress: Arc<AtomicU64>, reach: Reach) -> (u64, String) {
    let mut fz = Fuzzer::new(Rng::new(seed), progress);
    fz.start(reach);
    let expected = clean_draw();
    assert!(expected.color.chunks(4).any(|p| p == [64, 128, 191, 255]), "the clean draw shows its rectangle");
    assert!(expected.color.chunks(4).any(|p| p[0] > 0 && p[1] > 0 && p[2] < 191), "the clean draw shows its triangle");
    assert_eq!(glGetError(), GL_NO_ERROR, "the clean draw is error free");
    let panics_before = caught_panics();
    let mut bursts = 0u64;
    while fz.calls < calls {
        let burst = 1 + fz.rng.below(MAX_BURST);
        for _ in 0..burst {
            fz.one_call();
        }
        fz.come_home();
        assert_eq!(caught_panics(), panics_before, "a panic was caught at the C boundary, {}", fz.context());
        assert!(depth_buffer_is_sound(), "a depth value beyond 24 bits, {}", fz.context());
        fz.check_render_buffer();
        reset_state();
        let frame = clean_draw();
        let e = glGetError();
        assert_eq!(e, GL_NO_ERROR, "the clean draw recorded 0x{e:X}, {}", fz.context());
        if frame != expected {
            let wrong = frame.color.chunks(4).zip(expected.color.chunks(4)).filter(|(a, b)| a != b).count();
            let wrong_depth = frame.depth.iter().zip(&expected.depth).filter(|(a, b)| a != b).count();
            panic!("the clean draw differs ({wrong} colours, {wrong_depth} depths), {}", fz.context());
        }
        bursts += 1;
    }
    fz.finish();
    let (took, name, number) = fz.slowest;
    let callbacks = if reach == Reach::Windows { format!(", {} more in GLUT's callbacks", fz.callback_calls) } else { String::new() };
    (bursts, format!("{bursts} clean-draw checks{callbacks}, slowest call: {name} (call {number}) {took:.1?}"))
}

/// The tests take turns: GLUT's windows and the count of panics caught are the process's.
static ONE_RUN_AT_A_TIME: Mutex<()> = Mutex::new(());

/// Runs `workers` fuzz runs at once, each on its own thread with its own context (seeds
/// `seed`, `seed + 1`...), under a watchdog: every worker must keep making calls. A line on
/// stdout says what ran.
fn watched_runs(what: &str, reach: Reach, workers: u64, calls: u64) {
    let _turn = ONE_RUN_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let seed = setting("GLINT_FUZZ_SEED", DEFAULT_SEED);
    let messages = record_panic_messages();
    let started = Instant::now();
    let runs: Vec<_> = (0..workers)
        .map(|k| {
            let progress = Arc::new(AtomicU64::new(0));
            let finished = Arc::new(AtomicBool::new(false));
            let worker = {
                let (progress, finished) = (progress.clone(), finished.clone());
                std::thread::spawn(move || {
                    let outcome = fuzz(seed.wrapping_add(k), calls, progress, reach);
                    finished.store(true, Ordering::Release);
                    outcome
                })
            };
            (seed.wrapping_add(k), progress, finished, worker)
        })
        .collect();
    let mut last: Vec<(u64, Instant)> = runs.iter().map(|_| (0, Instant::now())).collect();
    while runs.iter().any(|(_, _, finished, worker)| !finished.load(Ordering::Acquire) && !worker.is_finished()) {
        std::thread::sleep(Duration::from_millis(50));
        for ((seed, progress, finished, _), (count, changed)) in runs.iter().zip(last.iter_mut()) {
            let now = progress.load(Ordering::Relaxed);
            if now != *count {
                (*count, *changed) = (now, Instant::now());
            }
            assert!(
                finished.load(Ordering::Acquire) || changed.elapsed() < HANG_LIMIT,
                "call {now} (seed {seed}) has run for {HANG_LIMIT:?}: glint hangs (rerun with GLINT_FUZZ_TRACE=1 to see it)"
            );
        }
    }
    let mut lines = String::new();
    for (seed, progress, _, worker) in runs {
        let outcome = worker.join();
        let caught = messages.lock().map(|m| m.join("\n")).unwrap_or_default();
        let (_, summary) = outcome.unwrap_or_else(|_| panic!("the fuzz run failed (seed {seed}):\n{caught}"));
        lines += &format!("fuzz_abi: {what}: {} calls survived (seed {seed}, {summary})\n", progress.load(Ordering::Relaxed));
    }
    lines += &format!("fuzz_abi: {what}: {:.1?}\n", started.elapsed());
    use std::io::Write;
    let _ = std::io::stdout().write_all(lines.as_bytes());
}

#[test]
fn random_calls_through_the_c_abi() {
    watched_runs("one context", Reach::Context, 1, setting("GLINT_FUZZ_CALLS", DEFAULT_CALLS));
}

/// The same calls, and GLUT's windows, callbacks, menus, input and main loop
/// (tests/fuzz/windows.rs).
#[test]
fn random_calls_with_glut_windows_and_callbacks() {
    watched_runs("GLUT windows", Reach::Windows, 1, setting("GLINT_FUZZ_CALLS", DEFAULT_CALLS));
}

/// Two threads calling at once, each with a context of its own: no state is shared between
/// contexts but the GL's own (report-once messages, the caught-panic count, GLUT's fonts).
#[test]
fn random_calls_from_two_threads_at_once() {
    watched_runs("two threads", Reach::Context, 2, setting("GLINT_FUZZ_CALLS", DEFAULT_CALLS) / 2);
}

/// Each case runs in microseconds; the bugs they pin took seconds.
const CASE_TIME_LIMIT: Duration = Duration::from_secs(1);

/// Calls the fuzzer found broken, or that lead to where it did, each on a fresh context: none
/// may panic or take long, and the clean draw after them must be right. (The thin-line walk
/// the fuzzer found taking 12.7 s is pinned by a raster unit test, src/raster/line.rs.)
#[test]
fn calls_the_fuzzer_found() {
    let _turn = ONE_RUN_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let cases: &[(&str, fn())] = &[
        // Flipping a scissor box far below the window to raster space overflowed i32.
        ("scissor box at i32::MIN", || {
            glEnable(GL_SCISSOR_TEST);
            glScissor(0, i32::MIN, 10, 0);
            glRectf(-1.0, -1.0, 1.0, 1.0);
        }),
        // Lines to points at infinity and at NaN: the clipped end point is NaN, which the line
        // set-up must drop at once rather than walk from (its cast to i32 is 0 or i32::MAX).
        ("line to infinity", || {
            glBegin(GL_LINES);
            glVertex3f(0.0, 0.0, 0.0);
            glVertex3f(f32::INFINITY, 0.0, 0.0);
            glVertex3f(f32::NEG_INFINITY, 0.5, 0.0);
            glVertex3f(0.0, 0.5, 0.0);
            glEnd();
        }),
        ("line to NaN", || {
            glBegin(GL_LINES);
            glVertex3f(f32::NAN, 0.0, 0.0);
            glVertex3f(0.2, 0.2, 0.0);
            glEnd();
        }),
        // Issue 28's probes, each an abort or a walk over every requested pixel before.
        ("huge pixel rectangles", || unsafe {
            glRasterPos2f(0.0, 0.0);
            glCopyPixels(100_000, 100_000, 100_000, 100_000, GL_DEPTH);
            glCopyPixels(0, 0, i32::MAX, i32::MAX, GL_COLOR);
            let mut pixel = [0u8; 4 + GUARD];
            glReadPixels(i32::MAX, 0, i32::MAX, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.as_mut_ptr() as *mut c_void);
            glReadPixels(i32::MIN, -5, i32::MAX, i32::MAX, GL_RGBA, GL_FLOAT, pixel.as_mut_ptr() as *mut c_void);
            assert!(pixel.iter().all(|&b| b == 0), "nothing inside the window, nothing written");
            glPixelZoom(f32::NAN, f32::NAN);
            glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.as_ptr() as *const c_void);
            glPixelZoom(1e30, 1e30);
            glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.as_ptr() as *const c_void);
            glPixelZoom(1.0, 1.0);
        }),
        ("every list name", || {
            assert_eq!(glGenLists(i32::MAX), 1);
            assert_eq!(glIsList(i32::MAX as u32), 1);
            assert_eq!(glGenLists(i32::MAX), i32::MAX as u32 + 1);
            glDeleteLists(1, i32::MAX);
            assert_eq!(glIsList(5), 0);
        }),
        ("draws of INT_MAX from NULL", || unsafe {
            glEnableClientState(GL_VERTEX_ARRAY);
            glVertexPointer(3, GL_FLOAT, 0, std::ptr::null());
            glDrawArrays(GL_TRIANGLES, 0, i32::MAX);
            glDrawElements(GL_TRIANGLES, i32::MAX, GL_UNSIGNED_INT, std::ptr::null());
            glDisableClientState(GL_VERTEX_ARRAY);
        }),
        // Image calls between glBegin and glEnd, which GL refuses, read the image under the
        // unpack state (glutBitmapString there, whose glPixelStorei calls are refused too).
        ("image calls between glBegin and glEnd", || unsafe {
            let image = [0xFFu8; 4];
            glPixelStorei(GL_UNPACK_SKIP_ROWS, 1 << 30);
            glBegin(GL_POINTS);
            glBitmap(8, 1, 0.0, 0.0, 1.0, 0.0, image.as_ptr());
            glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, image.as_ptr() as *const c_void);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA as i32, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.as_ptr() as *const c_void);
            glEnd();
            assert_eq!(glGetError(), GL_INVALID_OPERATION);
            // The same compiled and executed in a list.
            glNewList(1, GL_COMPILE_AND_EXECUTE);
            glBegin(GL_POINTS);
            glBitmap(8, 1, 0.0, 0.0, 1.0, 0.0, image.as_ptr());
            glEnd();
            glEndList();
            glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        }),
        // Client arrays enabled with no pointer given: drawing read through NULL.
        ("arrays enabled without pointers", || unsafe {
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_COLOR_ARRAY);
            glDrawArrays(GL_TRIANGLES, 0, 3);
            glArrayElement(1);
            glDisableClientState(GL_COLOR_ARRAY);
            glDisableClientState(GL_VERTEX_ARRAY);
        }),
    ];
    for (name, case) in cases {
        make_current(Some(Context::new(WIDTH as usize, HEIGHT as usize)));
        let expected = clean_draw();
        let panics_before = caught_panics();
        reset_state();
        let started = Instant::now();
        case();
        assert!(started.elapsed() < CASE_TIME_LIMIT, "{name} took {:?}", started.elapsed());
        assert_eq!(caught_panics(), panics_before, "{name}: a panic was caught at the C boundary");
        reset_state();
        assert!(clean_draw() == expected, "{name}: the clean draw after it differs");
        make_current(None);
    }
}

/// GLUT calls the fuzzer found broken, in a run with windows.
#[test]
fn glut_calls_the_fuzzer_found() {
    let _turn = ONE_RUN_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let mut fz = Fuzzer::new(Rng::new(1), Arc::new(AtomicU64::new(0)));
    fz.start(Reach::Windows);
    let panics_before = caught_panics();
    // The pointer's place in a subwindow moved to the far end of int overflowed.
    let top = unsafe { glutCreateWindow(c"top".as_ptr()) };
    let sub = glutCreateSubWindow(top, 0, 0, 8, 8);
    glutPassiveMotionFunc(Some(on_event_2));
    glutKeyboardFunc(Some(on_key));
    queue(InputEvent { window: top, position: Some((2, 2)), modifiers: 0, event: Event::Motion });
    glutMainLoopEvent();
    glutSetWindow(sub);
    glutPositionWindow(i32::MIN, i32::MIN);
    queue(InputEvent { window: top, position: None, modifiers: 0, event: Event::Key { code: b'a', down: true, repeat: false } });
    queue(InputEvent { window: top, position: Some((i32::MAX, i32::MAX)), modifiers: 0, event: Event::Motion });
    glutMainLoopEvent();
    assert_eq!(caught_panics(), panics_before, "a panic was caught at the C boundary");
    fz.finish();
}

/// The process's peak resident memory so far, in bytes.
fn peak_rss() -> u64 {
    // SAFETY: getrusage fills the struct it is given.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut usage) };
    usage.ru_maxrss as u64 * 1024
}

/// Long primitives are drawn in parts: a GL_POLYGON of ten million vertices and glDrawArrays of
/// fifty million elements (from pages no one wrote, so that the array costs no memory) raise
/// the peak memory by less than 64 MB (drawn whole, they took 235 and 64 bytes a vertex).
#[test]
fn long_primitives_run_in_bounded_memory() {
    const POLYGON: usize = 10_000_000;
    const ELEMENTS: usize = 50_000_000;
    let _turn = ONE_RUN_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    make_current(Some(Context::new(WIDTH as usize, HEIGHT as usize)));
    let before = peak_rss();
    unsafe {
        glBegin(GL_POLYGON);
        for k in 0..POLYGON {
            let a = k as f32 * (std::f32::consts::TAU / POLYGON as f32);
            glVertex2f(0.9 * a.cos(), 0.9 * a.sin());
        }
        glEnd();
        let bytes = ELEMENTS * 8;
        let zeros = libc::mmap(std::ptr::null_mut(), bytes, libc::PROT_READ, libc::MAP_PRIVATE | libc::MAP_ANONYMOUS | libc::MAP_NORESERVE, -1, 0);
        assert!(zeros != libc::MAP_FAILED);
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(2, GL_FLOAT, 0, zeros);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, ELEMENTS as i32);
        glDisableClientState(GL_VERTEX_ARRAY);
        glFinish();
        libc::munmap(zeros, bytes);
    }
    let grown = peak_rss().saturating_sub(before);
    let covered = with_context(|c| c.framebuffer.color.iter().filter(|p| p[0] != 0).count());
    make_current(None);
    assert!(covered > (WIDTH * HEIGHT) as usize / 2, "the polygon is drawn ({covered} pixels)");
    assert!(grown < 64 << 20, "peak memory grew by {} MB", grown >> 20);
}

#[test]
fn the_generator_is_deterministic_and_spread() {
    let (mut a, mut b) = (Rng::new(7), Rng::new(7));
    let draws: Vec<u64> = (0..1000).map(|_| a.below(10)).collect();
    assert!(draws.iter().zip((0..1000).map(|_| b.below(10))).all(|(x, y)| *x == y));
    for digit in 0..10 {
        let n = draws.iter().filter(|&&d| d == digit).count();
        assert!((60..140).contains(&n), "digit {digit} drawn {n} times of 1000");
    }
}
