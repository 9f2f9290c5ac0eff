//! glutMainLoop on a virtual clock, frame presentation, and writing the frame at the end,
//! however the program ends.

use super::callbacks::Callbacks;
use super::capture::{self, read_frame};
use super::{glut, names, Glut};
use crate::gl::report_once;

/// Virtual milliseconds per frame (60 frames a second), so animated programs are reproducible.
pub const FRAME_STEP_MS: u64 = 16;
/// Loop iterations without a redisplay after which the program counts as idle for good.
const MAX_IDLE_ITERATIONS: u32 = 100_000;

/// What the loop does next.
enum Step {
    Reshape(Callbacks, (i32, i32)),
    Display(Callbacks),
    Idle(unsafe extern "C" fn()),
    Timer(unsafe extern "C" fn(i32), i32),
    Finished,
}

/// glutMainLoop: reshape, visibility, then display; idle and timers drive further frames until
/// the wanted number of frames is presented or nothing more can happen.
pub fn main_loop() {
    let main = glut().main_window().map(|w| {
        w.reshape_pending = false;
        (w.callbacks, w.size)
    });
    let Some((callbacks, (w, h))) = main else {
        eprintln!("glint: glutMainLoop called with no window created");
        finish_and_exit(1);
    };
    make_main_window_current();
    reshape(&callbacks, w, h);
    // SAFETY: callbacks are the program's own C functions, called as GLUT would.
    unsafe {
        if let Some(f) = callbacks.visibility {
            f(names::GLUT_VISIBLE);
        }
        if let Some(f) = callbacks.window_status {
            f(names::GLUT_FULLY_RETAINED);
        }
    }
    let mut idle_iterations = 0;
    loop {
        if glut().leave_main_loop {
            break;
        }
        match next_step() {
            Step::Display(cb) => {
                idle_iterations = 0;
                display(&cb);
            }
            Step::Idle(f) => {
                idle_iterations += 1;
                if idle_iterations > MAX_IDLE_ITERATIONS {
                    break;
                }
                unsafe { f() };
                glut().clock_ms += FRAME_STEP_MS;
            }
            Step::Timer(f, value) => unsafe { f(value) },
            Step::Reshape(cb, (w, h)) => {
                make_main_window_current();
                reshape(&cb, w, h)
            }
            Step::Finished => break,
        }
    }
    let action = glut().action_on_close;
    if action == names::GLUT_ACTION_EXIT || !glut().leave_main_loop {
        finish_and_exit(0);
    }
    write_output_once();
}

/// Calls the reshape callback, or does what freeglut's default does (a full-window viewport).
pub fn reshape(callbacks: &Callbacks, w: i32, h: i32) {
    match callbacks.reshape {
        Some(f) => unsafe { f(w, h) },
        None => {
            if let Ok(gl) = super::gl_api::gl() {
                unsafe { (gl.viewport)(0, 0, w, h) };
            }
        }
    }
}

/// Decides what happens next: a pending redisplay first, then a timer that is due, then idle;
/// with nothing due but a later timer, the clock jumps to it.
fn next_step() -> Step {
    let mut g = glut();
    if let Some(w) = g.main_window() {
        if w.reshape_pending {
            w.reshape_pending = false;
            return Step::Reshape(w.callbacks, w.size);
        }
        if w.needs_redisplay && w.callbacks.display.is_some() {
            w.needs_redisplay = false;
            return Step::Display(w.callbacks);
        }
    }
    if let Some((f, value)) = take_due_timer(&mut g, false) {
        return Step::Timer(f, value);
    }
    if let Some(f) = g.idle {
        return Step::Idle(f);
    }
    match take_due_timer(&mut g, true) {
        Some((f, value)) => Step::Timer(f, value),
        None => Step::Finished,
    }
}

/// Removes and returns the earliest timer due now; with `jump`, the earliest at all, moving the
/// clock forward to it.
fn take_due_timer(g: &mut Glut, jump: bool) -> Option<(unsafe extern "C" fn(i32), i32)> {
    let (i, t) = g.timers.iter().enumerate().min_by_key(|(_, t)| (t.due_ms, t.seq)).map(|(i, t)| (i, *t))?;
    if t.due_ms > g.clock_ms && !jump {
        return None;
    }
    g.timers.remove(i);
    g.clock_ms = g.clock_ms.max(t.due_ms);
    t.func.map(|f| (f, t.value))
}

/// One frame: the display callback, presentation for single-buffered windows, and the end of
/// the run once enough frames are done.
fn display(callbacks: &Callbacks) {
    let started = std::time::Instant::now();
    make_main_window_current();
    if let Some(f) = callbacks.display {
        unsafe { f() };
    }
    let done = {
        let mut g = glut();
        g.clock_ms += FRAME_STEP_MS;
        g.capture.frames_done += 1;
        g.capture.frames_done >= g.capture.frames_wanted
    };
    if !glut().double_buffered() {
        present();
    }
    if done {
        // The last frame's time includes drawing what glint still has queued, so that a run's
        // frame times add up to all of its drawing.
        if let Ok(gl) = super::gl_api::gl() {
            unsafe { (gl.finish)() };
        }
    }
    record_frame_time(started.elapsed());
    if done {
        finish_and_exit(0);
    }
}

/// With GLINT_TIMING=FILE (set by `glint bench`), appends each frame's time in milliseconds
/// (the display callback with its glutSwapBuffers, or the capture of a single-buffered frame)
/// to FILE, one line per frame. A reference GL has finished the frame by then (it is read
/// back); glint has queued it and draws it while the next one is queued, at most one frame
/// behind (see `Framebuffer::present`), so over a run the time per frame is the rate at which
/// frames are drawn.
fn record_frame_time(elapsed: std::time::Duration) {
    use std::io::Write;
    use std::sync::{Mutex, OnceLock};
    static FILE: OnceLock<Option<Mutex<std::fs::File>>> = OnceLock::new();
    let file = FILE.get_or_init(|| {
        let path = std::env::var_os("GLINT_TIMING").filter(|p| !p.is_empty())?;
        let opened = std::fs::OpenOptions::new().create(true).append(true).open(&path);
        opened.map_err(|e| eprintln!("glint: cannot write timings to {}: {e}", path.to_string_lossy())).ok().map(Mutex::new)
    });
    if let Some(Ok(mut f)) = file.as_ref().map(Mutex::lock) {
        let _ = writeln!(f, "{:.4}", elapsed.as_secs_f64() * 1000.0);
    }
}

/// The first window's callbacks run with it as the current window and its context current,
/// as freeglut makes a window current for its callbacks.
fn make_main_window_current() {
    let mut g = glut();
    if let Some(id) = g.windows.first().map(|w| w.id) {
        g.make_current(id);
    }
}

/// Captures the main window's current contents as the presented frame (glutSwapBuffers, or the
/// end of display for a single-buffered window). Whichever window is current, the first one's
/// frame is captured, with its context current meanwhile.
pub fn present() {
    let mut g = glut();
    let previous = g.capture.last_presented.take();
    let presented = g.with_main_window_current(|window| {
        let (w, h) = (window.size.0.max(0) as usize, window.size.1.max(0) as usize);
        if window.context.as_mut().is_some_and(|c| c.present(w, h)) {
            return Ok(None);
        }
        // The new frame replaces the previous one, in its storage.
        read_frame(w, h, previous).map(Some)
    });
    match presented {
        Some(Ok(frame)) => {
            g.capture.presented_by_backend = frame.is_none();
            g.capture.last_presented = frame;
        }
        Some(Err(e)) => report_once(&format!("cannot capture the frame: {e}")),
        None => {}
    }
}

/// Writes the last presented frame (or, when none was presented, what the window holds now) to
/// the output, once.
pub fn write_output_once() {
    let (frame, name) = {
        let mut g = glut();
        if g.capture.written || g.windows.is_empty() {
            return;
        }
        g.capture.written = true;
        let presented = g.capture.last_presented.take();
        let by_backend = g.capture.presented_by_backend;
        let frame = g.with_main_window_current(|window| match presented {
            Some(frame) => Ok(frame),
            None => {
                let from_backend = if by_backend { window.context.as_mut().and_then(|c| c.presented_frame()) } else { None };
                match from_backend {
                    Some(frame) => Ok(frame),
                    None => read_frame(window.size.0.max(0) as usize, window.size.1.max(0) as usize, None),
                }
            }
        });
        (frame, g.program_name.clone())
    };
    let frame = match frame {
        Some(Ok(frame)) => frame,
        Some(Err(e)) => return eprintln!("glint: no frame to write: {e}"),
        None => return,
    };
    let (path, defaulted) = capture::output_path(&name);
    match capture::write_frame(&frame, &path) {
        Ok(()) if defaulted => eprintln!("glint: wrote the frame to {}", path.display()),
        Ok(()) => {}
        Err(e) => eprintln!("glint: {e}"),
    }
}

/// Writes the output and ends the process with `status`, running the program's atexit handlers
/// (which flush its stdio) as exit() does.
pub fn finish_and_exit(status: i32) -> ! {
    write_output_once();
    unsafe { libc::exit(status) }
}

/// Registered with atexit at glutInit: when the program ends on its own (exit() in a callback,
/// returning from main), its frame is still written.
pub extern "C" fn write_output_at_exit() {
    let _ = std::panic::catch_unwind(write_output_once);
}
