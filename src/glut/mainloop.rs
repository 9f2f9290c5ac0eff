//! glutMainLoop and glutMainLoopEvent on a virtual clock, frames as a display shows them, and
//! writing the frames at the end, however the program ends.
//!
//! Each iteration of the loop goes as freeglut's does: the input that came (the window
//! system's, or the script's due before the next frame) with the windows' reshapes, then the
//! timers due, then the redisplay of every window that asked for it, then idle (glutMainLoop
//! only). Every glutSwapBuffers (or display of a single-buffered window) presents the window's
//! picture; the windows presenting within one iteration make one frame (a top window and its
//! subwindows redrawn together), and a window presenting twice in one (a display callback
//! that loops) starts a new frame each time.

use super::capture::{self, read_frame, Presented};
use super::events::make_window_current;
use super::{display, glut, names, Glut};
use crate::gl::report_once;
use crate::image::RgbaImage;

/// Virtual milliseconds per frame (60 frames a second), so animated programs are reproducible.
pub const FRAME_STEP_MS: u64 = 16;
/// Iterations in a row in which only idle ran (no frame) after which the program counts as
/// idle for good; as many glutMainLoopEvent calls in which nothing happened end a headless run.
const MAX_IDLE_ITERATIONS: u32 = 100_000;
/// Virtual time without a frame after which a program counts as waiting for input: the
/// script's next events are delivered then, even if their frame has not come.
const INPUT_WAIT_MS: u64 = 1000;
/// Timers fired in one iteration at the most (see [`fire_due_timers`]).
const MAX_TIMERS_PER_ITERATION: u32 = 10_000;

/// What the loop remembers between iterations (and between glutMainLoopEvent calls).
pub struct LoopState {
    /// Iterations that ran idle since the last frame.
    idle_iterations: u32,
    /// glutMainLoopEvent calls in a row in which nothing happened.
    empty_events: u32,
    /// The frame count when it last changed, and the clock then.
    last_frame: (u32, u64),
}

impl LoopState {
    pub const fn new() -> LoopState {
        LoopState { idle_iterations: 0, empty_events: 0, last_frame: (0, 0) }
    }
}

/// What one iteration did.
#[derive(Clone, Copy, Default)]
struct Activity {
    /// Input was delivered, a window reshaped or a timer fired.
    handled: bool,
    /// Some window was redisplayed or presented a frame.
    drew: bool,
    idled: bool,
}

impl Activity {
    fn any(self) -> bool {
        self.handled || self.drew || self.idled
    }
}

/// glutMainLoop: runs iterations until the wanted number of frames is presented, the program
/// leaves the loop, its windows are gone, or nothing more can happen.
pub fn main_loop() {
    if glut().windows.is_empty() {
        eprintln!("glint: glutMainLoop called with no window created");
        finish_and_exit(1);
    }
    // As freeglut's, the loop runs until left again, even after an earlier one was.
    glut().leave_main_loop = false;
    loop {
        let mut activity = handle_events();
        // freeglut looks after the events, before idle: a loop left from idle still gets one
        // more pass of events, timers and redisplays.
        let leaving = {
            let g = glut();
            g.leave_main_loop || !g.windows.iter().any(|w| w.parent.is_none())
        };
        if !leaving {
            activity.idled = run_idle();
        }
        let activity = end_iteration(activity);
        if leaving || (!activity.any() && !wait_for_something()) {
            break;
        }
    }
    note_frames_short();
    // As freeglut's, the loop returns, unless glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE) says
    // exit, when it was left or its last window went; a headless run that ran out of frames
    // or of anything to do ends the program.
    let (action, returns) = {
        let g = glut();
        (g.action_on_close, g.leave_main_loop || !g.windows.iter().any(|w| w.parent.is_none()))
    };
    if action == names::GLUT_ACTION_EXIT || !returns {
        finish_and_exit(0);
    }
    write_output_once();
}

/// glutMainLoopEvent: one iteration of the loop without idle, as freeglut's, for programs that
/// run their own loop. Headless, a call with nothing to do moves on to what comes next (the
/// script's next events, the next timer), and when nothing can come any more the run ends as
/// glutMainLoop's would, rather than the program's loop spinning for ever.
pub fn main_loop_event() {
    if glut().windows.is_empty() {
        return;
    }
    if end_iteration(handle_events()).any() || display::windowed() {
        // On a screen the program's loop runs on real time: the call returns at once, as
        // freeglut's does.
        glut().looping.empty_events = 0;
        return;
    }
    let waited = wait_for_something();
    let gave_up = {
        let mut g = glut();
        g.looping.empty_events = if waited { 0 } else { g.looping.empty_events + 1 };
        g.looping.empty_events > MAX_IDLE_ITERATIONS
    };
    if gave_up {
        eprintln!("glint: the program keeps calling glutMainLoopEvent with nothing left to happen; the run ends");
        note_frames_short();
        finish_and_exit(0);
    }
}

/// An iteration up to idle, in freeglut's order (glutMainLoopEvent's part).
fn handle_events() -> Activity {
    let input = deliver_input();
    let reshaped = reshape_windows();
    let fired = fire_due_timers();
    Activity { handled: input || reshaped || fired, drew: redisplay_windows(), idled: false }
}

/// Calls the reshape callback, or does what freeglut's default does (a full-window viewport).
pub fn reshape(callbacks: &super::callbacks::Callbacks, w: i32, h: i32) {
    match callbacks.reshape {
        // SAFETY: the program's own callback.
        Some(f) => unsafe { f(w, h) },
        None => {
            if let Ok(gl) = super::gl_api::gl() {
                // SAFETY: a GL call with the window's context current.
                unsafe { (gl.viewport)(0, 0, w, h) };
            }
        }
    }
}

/// The window system's events that came, or the script's due before the next frame (its next
/// frame's, once the program has gone long enough without a frame: it waits for input).
fn deliver_input() -> bool {
    let queued = super::events::deliver_queued();
    if display::windowed() {
        return display::dispatch(Some(std::time::Duration::ZERO)) || queued;
    }
    let due = {
        let mut g = glut();
        let waited = g.clock_ms.saturating_sub(g.looping.last_frame.1) >= INPUT_WAIT_MS;
        let next_frame = g.capture.frames_done + 1;
        let Some(script) = g.script.as_mut() else { return queued };
        if waited { script.take_next_frame() } else { script.take_due(next_frame) }
    };
    deliver_script_events(due) || queued
}

/// Hands the script's events to GLUT; one that cannot be carried out is said with its line.
/// Whether there were any.
fn deliver_script_events(events: Vec<super::script::ScriptEvent>) -> bool {
    if events.is_empty() {
        return false;
    }
    for scripted in events {
        if let Err(e) = super::events::deliver(scripted.event) {
            eprintln!("glint: input script line {}: {e}", scripted.line);
        }
    }
    let mut g = glut();
    g.looping.last_frame.1 = g.clock_ms;
    true
}

/// Every window's pending reshape (a window system reports them with its events, before
/// timers). Whether there were any.
fn reshape_windows() -> bool {
    let pending: Vec<i32> = glut().windows.iter_mut().filter_map(|w| std::mem::take(&mut w.reshape_pending).then_some(w.id)).collect();
    pending.iter().for_each(|&id| first_or_new_reshape(id));
    !pending.is_empty()
}

/// A window's reshape: with the size it has, its reshape callback (glViewport by default), and
/// the first time, the visibility and window status callbacks, as when a window is mapped.
fn first_or_new_reshape(id: i32) {
    let Some((callbacks, size, first)) = glut().window(id).map(|w| (w.callbacks, w.size, !std::mem::replace(&mut w.mapped, true))) else {
        return;
    };
    make_window_current(id);
    reshape(&callbacks, size.0, size.1);
    if first {
        // SAFETY: the program's own callbacks, called as GLUT would.
        unsafe {
            if let Some(f) = callbacks.visibility {
                f(names::GLUT_VISIBLE);
            }
            if let Some(f) = callbacks.window_status {
                f(names::GLUT_FULLY_RETAINED);
            }
        }
    }
}

/// Fires the timers due now, earliest first (those due together in the order they were set),
/// before any redisplay, as freeglut does; a timer of 0 ms set by one of them is due now too.
/// freeglut's pass ends when the real clock ticks over, which virtual time never does, so a
/// timer setting itself again for ever gives way to the windows after a number of calls.
/// Whether any fired.
fn fire_due_timers() -> bool {
    let mut fired = 0;
    while fired < MAX_TIMERS_PER_ITERATION {
        let due = {
            let mut g = glut();
            let now = g.clock_ms;
            take_timer(&mut g, |t| t.due_ms <= now)
        };
        let Some(timer) = due else { break };
        fired += 1;
        if let Some(f) = timer.func {
            // SAFETY: the program's own callback, called as GLUT would.
            unsafe { f(timer.value) };
        }
    }
    fired > 0
}

/// Removes and returns the earliest timer (by due time, then order set) that `eligible` accepts.
fn take_timer(g: &mut Glut, eligible: impl Fn(&super::callbacks::Timer) -> bool) -> Option<super::callbacks::Timer> {
    let (i, _) = g.timers.iter().enumerate().filter(|(_, t)| eligible(t)).min_by_key(|(_, t)| (t.due_ms, t.seq))?;
    Some(g.timers.remove(i))
}

/// Redisplays every shown window that asked for it (with a display callback). Whether any.
fn redisplay_windows() -> bool {
    let ids: Vec<i32> = glut().windows.iter_mut().filter(|w| w.needs_redisplay && w.shown && w.callbacks.display.is_some()).map(|w| {
        w.needs_redisplay = false;
        w.id
    }).collect();
    ids.iter().for_each(|&id| display(id));
    !ids.is_empty()
}

/// The idle callback, unless idle has run so long without a frame that it no longer counts
/// (headless; on a screen it runs as long as the program keeps it). Whether it ran.
fn run_idle() -> bool {
    let idle = {
        let g = glut();
        let for_good = g.looping.idle_iterations > MAX_IDLE_ITERATIONS && !display::windowed();
        g.idle.filter(|_| !for_good)
    };
    let Some(f) = idle else { return false };
    // SAFETY: the program's own callback, called as GLUT would.
    unsafe { f() };
    true
}

/// Window `id`'s display callback with it current; a single-buffered window is presented
/// after it, with what it flushed where the context can tell.
fn display(id: i32) {
    let started = std::time::Instant::now();
    let Some((display, double)) = glut().window_ref(id).map(|w| (w.callbacks.display, w.double_buffered)) else { return };
    let flushes_before = flushes(id);
    make_window_current(id);
    if let Some(f) = display {
        // SAFETY: the program's own callback.
        unsafe { f() };
    }
    let single = glut().window_ref(id).filter(|_| !double).map(|w| (w.presents_at_flush, w.flushes_presented));
    match single {
        None => {}
        Some((false, _)) => {
            make_window_current(id);
            present();
        }
        Some((true, taken)) => match flushes(id) {
            now if now == flushes_before => report_once("the display callback of a single-buffered window ended without glFlush or glFinish: a display may show none of what it drew; glint shows what was flushed last"),
            now if now != taken => present_flushed(id),
            _ => {}
        },
    }
    record_frame_time(started.elapsed());
}

/// How many times window `id`'s context was flushed (glFlush, glFinish), where it counts them.
fn flushes(id: i32) -> u32 {
    glut().window_ref(id).and_then(|w| w.context.as_ref()).map_or(0, |c| c.flushes())
}

/// The end of an iteration: the clock moves on by a frame when it drew, presented or idled,
/// and the windows that presented during it make a frame.
fn end_iteration(mut activity: Activity) -> Activity {
    let presented = !glut().capture.presenting.is_empty();
    activity.drew |= presented;
    {
        let mut g = glut();
        if activity.drew || activity.idled {
            g.clock_ms = match display::elapsed_ms() {
                Some(real) => g.clock_ms.max(real),
                None => g.clock_ms + FRAME_STEP_MS,
            };
        }
        // Only a frame ends a run of idling: an iteration that skipped idle does not.
        let looping = &mut g.looping;
        if activity.drew {
            looping.idle_iterations = 0;
        } else if activity.idled {
            looping.idle_iterations += 1;
        }
    }
    if presented {
        complete_frame();
    }
    let mut g = glut();
    if g.capture.frames_done != g.looping.last_frame.0 {
        g.looping.last_frame = (g.capture.frames_done, g.clock_ms);
    }
    activity
}

/// After an iteration in which nothing happened: on a screen, waits for the window system's
/// events (up to the next timer); headless, the script's next events are delivered (the
/// program waits for input) or the clock jumps to the next timer. False when nothing can
/// happen any more.
fn wait_for_something() -> bool {
    if display::windowed() {
        let next_timer = glut().timers.iter().map(|t| t.due_ms).min();
        display::wait(next_timer);
        return true;
    }
    let next_input = glut().script.as_mut().map(|s| s.take_next_frame()).unwrap_or_default();
    if deliver_script_events(next_input) {
        return true;
    }
    let mut g = glut();
    let Some(due) = g.timers.iter().map(|t| t.due_ms).min() else { return false };
    g.clock_ms = g.clock_ms.max(due);
    true
}

/// A frame is complete: counted, written when `--every` asks, shown by a window system, and the
/// run ends when it was the last one wanted.
fn complete_frame() {
    let (frame, write, done) = {
        let mut g = glut();
        g.capture.presenting.clear();
        g.capture.frames_done += 1;
        let frame = g.capture.frames_done;
        let write = g.capture.every.is_some_and(|k| frame % k == 0);
        // A window on a screen stays until it is closed, unless a number of frames was asked.
        let counted = g.capture.frames_asked || !display::windowed();
        (frame, write, counted && frame >= g.capture.frames_wanted)
    };
    if write {
        write_frames(frame);
    }
    show_frames();
    if done {
        // The last frame's time includes drawing what glint still has queued, so that a run's
        // frame times add up to all of its drawing. Not on a window that presents at flushes:
        // this glFinish would show what the program did not flush.
        let at_flush = glut().current().is_some_and(|w| w.presents_at_flush);
        if let Some(gl) = super::gl_api::gl().ok().filter(|_| !at_flush) {
            // SAFETY: a GL call; without a current context it does nothing.
            unsafe { (gl.finish)() };
        }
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

/// glutSwapBuffers (and the end of a single-buffered window's display): the current window
/// shows what it drew. A window presenting again within the frame under way completes that
/// frame first (the clock moving on), so that every swap of a looping display is a frame.
/// On a single-buffered window that presents at flushes it is a glFlush, as freeglut's.
pub fn present() {
    let (id, at_flush) = {
        let g = glut();
        (g.current_window, g.window_ref(g.current_window).is_some_and(|w| w.presents_at_flush))
    };
    if at_flush {
        if let Ok(gl) = super::gl_api::gl() {
            // SAFETY: a GL call with the window's context current (glFinish flushes as glFlush).
            unsafe { (gl.finish)() };
        }
        present_flushed(id);
        return;
    }
    complete_frame_under_way(id);
    let mut g = glut();
    let Some(window) = g.window(id) else { return };
    let (w, h) = (window.size.0.max(0) as usize, window.size.1.max(0) as usize);
    let previous = std::mem::replace(&mut window.presented, Presented::Nothing);
    window.presented = if window.context.as_mut().is_some_and(|c| c.present(w, h)) {
        Presented::ByBackend
    } else {
        // The new frame replaces the previous one, in its storage.
        let reuse = match previous {
            Presented::ReadBack(frame) => Some(frame),
            _ => None,
        };
        match read_frame(w, h, reuse) {
            Ok(frame) => Presented::ReadBack(frame),
            Err(e) => {
                report_once(&format!("cannot capture the frame: {e}"));
                Presented::Nothing
            }
        }
    };
    g.capture.presenting.push(id);
}

/// Window `id` presents what its context presented at the program's last flush.
fn present_flushed(id: i32) {
    let flushes = flushes(id);
    complete_frame_under_way(id);
    let mut g = glut();
    let Some(window) = g.window(id) else { return };
    window.presented = Presented::ByBackend;
    window.flushes_presented = flushes;
    g.capture.presenting.push(id);
}

/// When window `id` already presented within the frame under way, that frame is complete and
/// the clock moves on.
fn complete_frame_under_way(id: i32) {
    let again = glut().capture.presenting.contains(&id);
    if again {
        glut().clock_ms += FRAME_STEP_MS;
        complete_frame();
    }
}

/// What window `id` shows now, top row first, without its subwindows: its last presented
/// frame; black for a double-buffered window never swapped (what a display shows of it); what
/// it holds for a single-buffered one.
fn window_picture(g: &mut Glut, id: i32) -> Result<RgbaImage, String> {
    let current = g.current_window;
    let window = g.window(id).ok_or_else(|| format!("there is no window {id}"))?;
    let (w, h) = (window.size.0.max(1) as u32, window.size.1.max(1) as u32);
    if window.presents_at_flush {
        // What it shows is what it flushed last, whether GLUT took it at a display's end or
        // not (a program that draws and exits); never flushed, it shows nothing.
        let flushed = window.context.as_ref().is_some_and(|c| c.flushes() > 0);
        window.presented = if flushed { Presented::ByBackend } else { Presented::Nothing };
    }
    if matches!(window.presented, Presented::Nothing) && (window.double_buffered || window.presents_at_flush) {
        return Ok(RgbaImage::new(w, h));
    }
    if let Presented::ReadBack(frame) = &window.presented {
        return Ok(frame.to_image());
    }
    // Only when another window is current: at exit, OSMesa crashes making a context current
    // again.
    if current != id {
        g.make_current(id);
    }
    let window = g.window(id).ok_or("the window went")?;
    let picture = match window.presented {
        Presented::ByBackend => window.context.as_mut().and_then(|c| c.presented_frame()).ok_or_else(|| "the presented frame is gone".to_string()),
        _ => read_frame(w as usize, h as usize, None),
    };
    if current != id {
        g.make_current(current);
    }
    picture.map(|frame| frame.to_image())
}

/// What a screen shows of top-level window `id`: its picture with its shown subwindows on top,
/// each at its place (the last created on top).
pub fn composed_picture(g: &mut Glut, id: i32) -> Result<RgbaImage, String> {
    let mut picture = window_picture(g, id)?;
    for child in g.children(id) {
        let Some((shown, position)) = g.window_ref(child).map(|w| (w.shown, w.position)) else { continue };
        if shown {
            let child_picture = composed_picture(g, child)?;
            capture::overlay(&mut picture, &child_picture, position);
        }
    }
    Ok(picture)
}

/// Hands every top-level window's picture to the window system's frame sink, if there is one.
fn show_frames() {
    let mut g = glut();
    let Some(mut sink) = g.sink.take() else { return };
    let tops: Vec<i32> = g.windows.iter().filter(|w| w.parent.is_none()).map(|w| w.id).collect();
    for id in tops {
        match composed_picture(&mut g, id) {
            Ok(picture) => sink.show(id, &picture),
            Err(e) => report_once(&format!("cannot show window {id}: {e}")),
        }
    }
    g.sink = Some(sink);
}

/// Writes the frame of every top-level window, numbered `frame` where the output name asks.
fn write_frames(frame: u32) {
    let (tops, name) = {
        let mut g = glut();
        if g.capture.last_written == Some(frame) {
            return;
        }
        g.capture.last_written = Some(frame);
        let tops: Vec<i32> = g.windows.iter().filter(|w| w.parent.is_none()).map(|w| w.id).collect();
        (tops, g.program_name.clone())
    };
    for id in tops {
        write_window(id, frame, &name);
    }
}

/// Writes top-level window `id`'s frame, saying where when the name was defaulted.
fn write_window(id: i32, frame: u32, program: &str) {
    note_never_swapped(id);
    let picture = composed_picture(&mut glut(), id);
    let (path, defaulted) = capture::output_path(program, id, frame);
    if defaulted && display::windowed() {
        // The window on the screen was the output; a file only when one is named.
        return;
    }
    if let Some([r, g, b]) = picture.as_ref().ok().and_then(capture::single_colour) {
        eprintln!("glint: window {id}'s frame {frame} is one colour throughout ({r}, {g}, {b}): nothing was drawn on it, or all of it fell outside the view");
    }
    match picture.and_then(|p| capture::write_image(p, &path)) {
        Ok(()) if defaulted => eprintln!("glint: wrote the frame to {}", path.display()),
        Ok(()) => {}
        Err(e) => {
            eprintln!("glint: no frame written for window {id}: {e}; exit status {}", capture::FRAME_NOT_WRITTEN);
            glut().capture.write_failed = true;
        }
    }
}

/// glutDestroyWindow of top-level window `id`: its frame is written now, unless the output
/// was written already.
pub fn write_window_before_it_goes(id: i32) {
    let (frame, name) = {
        let g = glut();
        if g.capture.written {
            return;
        }
        (g.capture.frames_done.max(1), g.program_name.clone())
    };
    write_window(id, frame, &name);
}

/// Says once that a double-buffered program never swapped: a display shows nothing of it.
fn note_never_swapped(id: i32) {
    let g = glut();
    let never = g.window_ref(id).is_some_and(|w| w.double_buffered && matches!(w.presented, Presented::Nothing));
    if never && g.capture.frames_done == 0 {
        report_once("the program never called glutSwapBuffers on its double-buffered window: a display shows it black, and so does the frame written");
    }
}

/// `--frames N` past the last frame the program presented: says which frame is written.
fn note_frames_short() {
    let g = glut();
    let (done, wanted) = (g.capture.frames_done, g.capture.frames_wanted);
    if g.capture.frames_asked && done < wanted {
        eprintln!("glint: the program presented {done} frame(s), not {wanted}; the frame written is frame {done}");
    }
}

/// Writes the frames of every top-level window (numbered as the last frame) once.
pub fn write_output_once() {
    let frame = {
        let mut g = glut();
        if g.capture.written || g.windows.is_empty() {
            return;
        }
        g.capture.written = true;
        g.capture.frames_done.max(1)
    };
    write_frames(frame);
}

/// Writes the output and ends the process with `status`, running the program's atexit handlers
/// (which flush its stdio) as exit() does.
pub fn finish_and_exit(status: i32) -> ! {
    write_output_once();
    let status = if glut().capture.write_failed { capture::FRAME_NOT_WRITTEN } else { status };
    // SAFETY: exit() as the program itself would call it.
    unsafe { libc::exit(status) }
}

/// Registered with atexit at glutInit: when the program ends on its own (exit() in a callback,
/// returning from main), its frame is still written; if it cannot be, the process ends with
/// FRAME_NOT_WRITTEN instead of the program's status.
pub extern "C" fn write_output_at_exit() {
    let _ = std::panic::catch_unwind(write_output_once);
    if glut().capture.write_failed {
        // SAFETY: flushing every stdio stream, as exit() would after this handler, then ending
        // the process with the status that tells the frame is missing.
        unsafe {
            libc::fflush(std::ptr::null_mut());
            libc::_exit(capture::FRAME_NOT_WRITTEN)
        }
    }
}
