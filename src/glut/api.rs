//! The exported glut* entry points. build.rs writes one `extern "C"` function per line of
//! src/glut/glut.api into OUT_DIR/glut_entry_points.rs, included here, so this module's scope is
//! what those lines' Rust expressions see; the functions below are the ones they call.

use super::callbacks::{Callbacks, Timer};
use super::enums::GLUTproc;
use super::shapes_polyhedra as polyhedra;
use super::teapot::Teaset;
use super::enums::*;
use super::{args, capture, desktop, events, glut, mainloop, menus, names, proc_address, script, shape_calls, text, window};
use crate::gl::report_once;
use crate::gl::types::*;
use std::ffi::{c_char, c_int, c_uchar, c_uint, c_void, CStr};

include!(concat!(env!("OUT_DIR"), "/glut_entry_points.rs"));

/// What every glut* call of glut.api's `stub` lines does: says once that it is missing.
fn not_implemented<R: Default>(name: &str) -> R {
    report_once(&format!("{name} is not implemented yet"));
    R::default()
}

/// A C string as Rust text (lossily), empty for a null pointer.
unsafe fn c_string(s: *const c_char) -> String {
    if s.is_null() { String::new() } else { CStr::from_ptr(s).to_string_lossy().into_owned() }
}

/// glutExtensionSupported: `name` is one whole word of the current GL's extension string.
fn extension_supported(name: &str) -> bool {
    if name.is_empty() || name.contains(' ') || glut().current_window == 0 {
        return false;
    }
    let Ok(gl) = super::gl_api::gl() else { return false };
    // SAFETY: glGetString takes any enum and gives NULL or a NUL-terminated string that lives
    // with the context.
    let extensions = unsafe { c_bytes((gl.get_string)(crate::gl::enums::GL_EXTENSIONS)) };
    extensions.split(|&b| b == b' ').any(|word| word == name.as_bytes())
}

/// The bytes of a C string, none for a null pointer.
unsafe fn c_bytes<'a>(s: *const c_uchar) -> &'a [u8] {
    if s.is_null() { &[] } else { CStr::from_ptr(s as *const c_char).to_bytes() }
}

/// glutInit: takes the standard X11 options out of argv (updating argc), reads GLINT_FRAMES,
/// and arranges for the frame to be written however the program ends.
unsafe fn init(argcp: *mut c_int, argv: *mut *mut c_char) {
    let argc = if argcp.is_null() || argv.is_null() { 0 } else { (*argcp).max(0) as usize };
    let args: Vec<String> = (0..argc).map(|i| c_string(*argv.add(i))).collect();
    let program = args.first().map(|a| a.rsplit('/').next().unwrap_or(a).to_string()).unwrap_or_default();
    let (options, keep) = args::strip_standard_options(args.get(1..).unwrap_or(&[]));
    if argc > 0 {
        let kept: Vec<*mut c_char> = keep.iter().map(|&i| *argv.add(i + 1)).collect();
        for (slot, p) in kept.iter().enumerate() {
            *argv.add(slot + 1) = *p;
        }
        *argcp = 1 + kept.len() as c_int;
        if (kept.len() + 1) < argc {
            *argv.add(kept.len() + 1) = std::ptr::null_mut();
        }
    }
    let mut g = glut();
    if g.initialized {
        return;
    }
    g.initialized = true;
    g.program_name = if program.is_empty() { executable_name() } else { program };
    let frames = capture::frames_from_env();
    g.capture.frames_asked = frames.is_some();
    g.capture.every = capture::every_from_env();
    g.script = match script::from_env() {
        Ok(script) => script,
        Err(e) => {
            // Running without the input asked for would write frames that mean nothing.
            eprintln!("glint: {e}");
            drop(g);
            libc::exit(2);
        }
    };
    g.capture.frames_wanted = frames.or(g.script.as_ref().map(|s| s.last_frame())).unwrap_or(1);
    if let Some(geometry) = options.geometry {
        if let Some((width, height)) = geometry.size {
            drop(g);
            window::refuse_oversized("-geometry", width, height);
            g = glut();
        }
        g.init_size = geometry.size.unwrap_or(g.init_size);
        g.init_position = geometry.position.unwrap_or(g.init_position);
    }
    libc::atexit(mainloop::write_output_at_exit);
}

fn executable_name() -> String {
    std::env::current_exe().ok().and_then(|p| p.file_name().map(|n| n.to_string_lossy().into_owned())).unwrap_or_else(|| "glint".into())
}

fn init_window_size(width: c_int, height: c_int) {
    window::refuse_oversized("glutInitWindowSize", width, height);
    if width > 0 && height > 0 {
        glut().init_size = (width, height);
    }
}

fn init_display_string(spec: &str) {
    if spec.split_whitespace().any(|w| w.starts_with("double")) {
        glut().display_mode |= names::GLUT_DOUBLE;
    }
}

fn set_window_title(title: String) {
    if let Some(w) = glut().current() {
        super::display::set_title(w.id, &title);
        w.title = title;
    }
}

fn position_window(x: c_int, y: c_int) {
    if let Some(w) = glut().current() {
        w.position = (x, y);
        if w.parent.is_none() {
            super::display::set_position(w.id, (x, y));
        }
    }
}

fn set_option(what: GLenum, value: c_int) {
    if what as c_int == names::GLUT_ACTION_ON_WINDOW_CLOSE {
        glut().action_on_close = value;
    }
}

/// Sets a callback of the current window.
fn set_callback(f: impl FnOnce(&mut Callbacks)) {
    if let Some(w) = glut().current() {
        f(&mut w.callbacks);
    }
}

fn add_timer(ms: c_uint, func: Option<unsafe extern "C" fn(c_int)>, value: c_int) {
    let mut g = glut();
    let seq = g.timer_seq;
    g.timer_seq += 1;
    let due_ms = super::display::now_ms(g.clock_ms) + ms as u64;
    g.timers.push(Timer { due_ms, seq, func, value });
}

/// glutDeviceGet: a keyboard and a three-button mouse, and the key repeat settings.
fn device_get(what: GLenum) -> c_int {
    let mut g = glut();
    match what {
        GLUT_HAS_KEYBOARD | GLUT_HAS_MOUSE => 1,
        GLUT_NUM_MOUSE_BUTTONS => 3,
        GLUT_DEVICE_IGNORE_KEY_REPEAT => g.current().is_some_and(|w| w.ignore_key_repeat) as c_int,
        GLUT_DEVICE_KEY_REPEAT => g.input.key_repeat,
        _ => 0,
    }
}

/// Reads the sponge's `double offset[3]`; None for NULL (freeglut would crash).
unsafe fn read_offset(offset: *const GLdouble) -> Option<[GLdouble; 3]> {
    (!offset.is_null()).then(|| std::ptr::read_unaligned(offset as *const [GLdouble; 3]))
}

/// glutGet: window geometry and format, the virtual clock, and the init values.
fn glut_get(what: GLenum) -> c_int {
    let mut g = glut();
    let mode = g.display_mode;
    let (init_size, init_pos) = (g.init_size, g.init_position);
    let clock = super::display::now_ms(g.clock_ms);
    let window = g.current().map(|w| (w.size, w.position, w.parent.unwrap_or(0), w.cursor, w.full_screen.is_some()));
    let ((w, h), (x, y), parent, cursor, full_screen) = window.unwrap_or(((0, 0), (0, 0), 0, 0, false));
    let screen = super::display::screen_size(g.current_window).unwrap_or(super::SCREEN_SIZE);
    let children = g.children(g.current_window).len() as c_int;
    let bit = |b: u32| (mode & b != 0) as c_int;
    match what {
        0x0064 => x,
        0x0065 => y,
        0x0066 => w,
        0x0067 => h,
        0x0068 => 32,
        0x0069 => 8,
        0x006A => 24,
        0x006B..=0x006E => 8,
        0x006F..=0x0072 => 16 * bit(names::GLUT_ACCUM),
        0x0073 => bit(names::GLUT_DOUBLE),
        0x0074 => (mode & names::GLUT_INDEX == 0) as c_int,
        GLUT_WINDOW_PARENT => parent,
        GLUT_WINDOW_NUM_CHILDREN => children,
        GLUT_WINDOW_CURSOR => cursor,
        GLUT_WINDOW_COLORMAP_SIZE | GLUT_WINDOW_NUM_SAMPLES | GLUT_WINDOW_STEREO => 0,
        0x00C8 => screen.0,
        0x00C9 => screen.1,
        0x00CA => screen.0 * 254 / 960,
        0x00CB => screen.1 * 254 / 960,
        GLUT_MENU_NUM_ITEMS => menus::current_item_count(&g),
        0x0190 => 1,
        0x01F4 => init_pos.0,
        0x01F5 => init_pos.1,
        0x01F6 => init_size.0,
        0x01F7 => init_size.1,
        0x01F8 => mode as c_int,
        0x02BC => clock.min(c_int::MAX as u64) as c_int,
        0x007C => g.initialized as c_int,
        0x01F9 => g.action_on_close,
        0x01FA | 0x01FB => 0,
        0x01FC => 30400,
        GLUT_FULL_SCREEN => full_screen as c_int,
        _ => -1,
    }
}
