//! The exported glut* entry points of headless GLUT, with freeglut's C signatures.

use crate::glut::callbacks::{Callbacks, Timer};
// Callback parameters are spelled out (not aliased) so cbindgen writes C function-pointer types.
use crate::glut::{args, capture, glut, mainloop, names, window, SCREEN_SIZE};
use std::ffi::{c_char, c_int, c_uchar, c_uint, c_void, CStr};

/// Runs `f` unless it panics; GLUT entry points must never unwind into C.
fn guarded<R: Default>(f: impl FnOnce() -> R) -> R {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or_else(|_| {
        crate::abi::dispatch::report_caught_panic("internal error in a GLUT call (caught)");
        R::default()
    })
}

unsafe fn c_string(s: *const c_char) -> String {
    if s.is_null() { String::new() } else { CStr::from_ptr(s).to_string_lossy().into_owned() }
}

/// glutInit: takes the standard X11 options out of argv (updating argc), reads GLINT_FRAMES,
/// and arranges for the frame to be written however the program ends.
#[no_mangle]
pub unsafe extern "C" fn glutInit(argcp: *mut c_int, argv: *mut *mut c_char) {
    guarded(|| {
        let argc = if argcp.is_null() { 0 } else { (*argcp).max(0) as usize };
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
        g.capture.frames_wanted = capture::frames_from_env();
        if let Some(geometry) = options.geometry {
            g.init_size = geometry.size.unwrap_or(g.init_size);
            g.init_position = geometry.position.unwrap_or(g.init_position);
        }
        libc::atexit(mainloop::write_output_at_exit);
    })
}

fn executable_name() -> String {
    std::env::current_exe().ok().and_then(|p| p.file_name().map(|n| n.to_string_lossy().into_owned())).unwrap_or_else(|| "glint".into())
}

#[no_mangle]
pub extern "C" fn glutInitDisplayMode(mode: c_uint) {
    guarded(|| glut().display_mode = mode)
}

/// glutInitDisplayString: every capability is accepted; "double" selects double buffering.
#[no_mangle]
pub unsafe extern "C" fn glutInitDisplayString(spec: *const c_char) {
    let spec = c_string(spec);
    guarded(|| {
        let double = spec.split_whitespace().any(|w| w.starts_with("double"));
        let mut g = glut();
        if double {
            g.display_mode |= names::GLUT_DOUBLE;
        }
    })
}

#[no_mangle]
pub extern "C" fn glutInitWindowSize(width: c_int, height: c_int) {
    guarded(|| {
        if width > 0 && height > 0 {
            glut().init_size = (width, height);
        }
    })
}

#[no_mangle]
pub extern "C" fn glutInitWindowPosition(x: c_int, y: c_int) {
    guarded(|| glut().init_position = (x, y))
}

#[no_mangle]
pub unsafe extern "C" fn glutCreateWindow(title: *const c_char) -> c_int {
    let title = c_string(title);
    guarded(|| window::create_window(title))
}

/// Subwindows are kept (their callbacks can be set) but, like further top-level windows, not
/// drawn.
#[no_mangle]
pub extern "C" fn glutCreateSubWindow(_parent: c_int, _x: c_int, _y: c_int, width: c_int, height: c_int) -> c_int {
    guarded(|| {
        let saved = glut().init_size;
        glut().init_size = (width.max(1), height.max(1));
        let id = window::create_window(String::new());
        glut().init_size = saved;
        id
    })
}

#[no_mangle]
pub extern "C" fn glutDestroyWindow(id: c_int) {
    guarded(|| {
        let mut g = glut();
        if g.windows.first().map(|w| w.id) == Some(id) {
            // Destroying the window a headless run draws ends the run, with its frame.
            drop(g);
            mainloop::finish_and_exit(0);
        }
        g.windows.retain(|w| w.id != id);
    })
}

#[no_mangle]
pub extern "C" fn glutSetWindow(id: c_int) {
    guarded(|| {
        let mut g = glut();
        if g.windows.iter().any(|w| w.id == id) {
            g.current_window = id;
        }
    })
}

#[no_mangle]
pub extern "C" fn glutGetWindow() -> c_int {
    guarded(|| glut().current_window)
}

#[no_mangle]
pub unsafe extern "C" fn glutSetWindowTitle(title: *const c_char) {
    let title = c_string(title);
    guarded(|| {
        if let Some(w) = glut().current() {
            w.title = title;
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glutSetIconTitle(_title: *const c_char) {}

#[no_mangle]
pub extern "C" fn glutReshapeWindow(width: c_int, height: c_int) {
    guarded(|| window::reshape_window(width, height))
}

#[no_mangle]
pub extern "C" fn glutPositionWindow(x: c_int, y: c_int) {
    guarded(|| {
        if let Some(w) = glut().current() {
            w.position = (x, y);
        }
    })
}

#[no_mangle]
pub extern "C" fn glutShowWindow() {}
#[no_mangle]
pub extern "C" fn glutHideWindow() {}
#[no_mangle]
pub extern "C" fn glutIconifyWindow() {}
#[no_mangle]
pub extern "C" fn glutFullScreen() {}
#[no_mangle]
pub extern "C" fn glutLeaveFullScreen() {}
#[no_mangle]
pub extern "C" fn glutFullScreenToggle() {}
#[no_mangle]
pub extern "C" fn glutPopWindow() {}
#[no_mangle]
pub extern "C" fn glutPushWindow() {}
#[no_mangle]
pub extern "C" fn glutSetCursor(_cursor: c_int) {}
#[no_mangle]
pub extern "C" fn glutWarpPointer(_x: c_int, _y: c_int) {}
#[no_mangle]
pub extern "C" fn glutIgnoreKeyRepeat(_ignore: c_int) {}
#[no_mangle]
pub extern "C" fn glutSetKeyRepeat(_mode: c_int) {}
#[no_mangle]
pub extern "C" fn glutReportErrors() {}

#[no_mangle]
pub extern "C" fn glutPostRedisplay() {
    guarded(|| window::post_redisplay(None))
}

#[no_mangle]
pub extern "C" fn glutPostWindowRedisplay(id: c_int) {
    guarded(|| window::post_redisplay(Some(id)))
}

/// glutSwapBuffers presents the frame: glint captures it here.
#[no_mangle]
pub extern "C" fn glutSwapBuffers() {
    guarded(mainloop::present)
}

#[no_mangle]
pub extern "C" fn glutMainLoop() {
    guarded(mainloop::main_loop)
}

#[no_mangle]
pub extern "C" fn glutLeaveMainLoop() {
    guarded(|| glut().leave_main_loop = true)
}

/// glutMainLoopEvent: one pass of the loop is a frame in a headless run.
#[no_mangle]
pub extern "C" fn glutMainLoopEvent() {
    crate::gl::report_once("glutMainLoopEvent is accepted but does nothing headless");
}

#[no_mangle]
pub extern "C" fn glutSetOption(what: c_uint, value: c_int) {
    guarded(|| {
        if what as c_int == names::GLUT_ACTION_ON_WINDOW_CLOSE {
            glut().action_on_close = value;
        }
    })
}

/// glutGet: window geometry and format, the virtual clock, and the init values.
#[no_mangle]
pub extern "C" fn glutGet(what: c_uint) -> c_int {
    guarded(|| glut_get(what))
}

fn glut_get(what: c_uint) -> c_int {
    let mut g = glut();
    let mode = g.display_mode;
    let (init_size, init_pos) = (g.init_size, g.init_position);
    let clock = g.clock_ms;
    let window = g.current().map(|w| (w.size, w.position));
    let ((w, h), (x, y)) = window.unwrap_or(((0, 0), (0, 0)));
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
        0x0075 | 0x0076 | 0x0077 | 0x0078 | 0x0079 | 0x007A => 0,
        0x00C8 => SCREEN_SIZE.0,
        0x00C9 => SCREEN_SIZE.1,
        0x00CA => SCREEN_SIZE.0 * 254 / 960,
        0x00CB => SCREEN_SIZE.1 * 254 / 960,
        0x012C => 0,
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
        _ => -1,
    }
}

#[no_mangle]
pub extern "C" fn glutDeviceGet(_what: c_uint) -> c_int {
    0
}

#[no_mangle]
pub extern "C" fn glutGetModifiers() -> c_int {
    0
}

#[no_mangle]
pub extern "C" fn glutLayerGet(_what: c_uint) -> c_int {
    0
}

#[no_mangle]
pub unsafe extern "C" fn glutExtensionSupported(name: *const c_char) -> c_int {
    let name = c_string(name);
    guarded(|| (name == "GL_WIN_phong_shading") as c_int)
}

/// Sets a callback of the current window.
fn set_callback(f: impl FnOnce(&mut Callbacks)) {
    guarded(|| {
        if let Some(w) = glut().current() {
            f(&mut w.callbacks);
        }
    })
}

#[no_mangle]
pub extern "C" fn glutDisplayFunc(f: Option<unsafe extern "C" fn()>) {
    set_callback(|c| c.display = f)
}
#[no_mangle]
pub extern "C" fn glutReshapeFunc(f: Option<unsafe extern "C" fn(c_int, c_int)>) {
    set_callback(|c| c.reshape = f)
}
#[no_mangle]
pub extern "C" fn glutVisibilityFunc(f: Option<unsafe extern "C" fn(c_int)>) {
    set_callback(|c| c.visibility = f)
}
#[no_mangle]
pub extern "C" fn glutWindowStatusFunc(f: Option<unsafe extern "C" fn(c_int)>) {
    set_callback(|c| c.window_status = f)
}
#[no_mangle]
pub extern "C" fn glutEntryFunc(f: Option<unsafe extern "C" fn(c_int)>) {
    set_callback(|c| c.entry = f)
}
#[no_mangle]
pub extern "C" fn glutKeyboardFunc(f: Option<unsafe extern "C" fn(c_uchar, c_int, c_int)>) {
    set_callback(|c| c.keyboard = f)
}
#[no_mangle]
pub extern "C" fn glutKeyboardUpFunc(f: Option<unsafe extern "C" fn(c_uchar, c_int, c_int)>) {
    set_callback(|c| c.keyboard_up = f)
}
#[no_mangle]
pub extern "C" fn glutSpecialFunc(f: Option<unsafe extern "C" fn(c_int, c_int, c_int)>) {
    set_callback(|c| c.special = f)
}
#[no_mangle]
pub extern "C" fn glutSpecialUpFunc(f: Option<unsafe extern "C" fn(c_int, c_int, c_int)>) {
    set_callback(|c| c.special_up = f)
}
#[no_mangle]
pub extern "C" fn glutMouseFunc(f: Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int)>) {
    set_callback(|c| c.mouse = f)
}
#[no_mangle]
pub extern "C" fn glutMotionFunc(f: Option<unsafe extern "C" fn(c_int, c_int)>) {
    set_callback(|c| c.motion = f)
}
#[no_mangle]
pub extern "C" fn glutPassiveMotionFunc(f: Option<unsafe extern "C" fn(c_int, c_int)>) {
    set_callback(|c| c.passive_motion = f)
}
#[no_mangle]
pub extern "C" fn glutMouseWheelFunc(f: Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int)>) {
    set_callback(|c| c.mouse_wheel = f)
}
#[no_mangle]
pub extern "C" fn glutCloseFunc(f: Option<unsafe extern "C" fn()>) {
    set_callback(|c| c.close = f)
}
#[no_mangle]
pub extern "C" fn glutWMCloseFunc(f: Option<unsafe extern "C" fn()>) {
    set_callback(|c| c.close = f)
}
#[no_mangle]
pub extern "C" fn glutPositionFunc(f: Option<unsafe extern "C" fn(c_int, c_int)>) {
    set_callback(|c| c.position = f)
}
#[no_mangle]
pub extern "C" fn glutSpaceballMotionFunc(f: Option<unsafe extern "C" fn(c_int, c_int, c_int)>) {
    set_callback(|c| c.spaceball_motion = f)
}
#[no_mangle]
pub extern "C" fn glutSpaceballRotateFunc(f: Option<unsafe extern "C" fn(c_int, c_int, c_int)>) {
    set_callback(|c| c.spaceball_rotate = f)
}
#[no_mangle]
pub extern "C" fn glutSpaceballButtonFunc(f: Option<unsafe extern "C" fn(c_int, c_int)>) {
    set_callback(|c| c.spaceball_button = f)
}
#[no_mangle]
pub extern "C" fn glutButtonBoxFunc(f: Option<unsafe extern "C" fn(c_int, c_int)>) {
    set_callback(|c| c.button_box = f)
}
#[no_mangle]
pub extern "C" fn glutDialsFunc(f: Option<unsafe extern "C" fn(c_int, c_int)>) {
    set_callback(|c| c.dials = f)
}
#[no_mangle]
pub extern "C" fn glutTabletMotionFunc(f: Option<unsafe extern "C" fn(c_int, c_int)>) {
    set_callback(|c| c.tablet_motion = f)
}
#[no_mangle]
pub extern "C" fn glutTabletButtonFunc(f: Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int)>) {
    set_callback(|c| c.tablet_button = f)
}
#[no_mangle]
pub extern "C" fn glutJoystickFunc(f: Option<unsafe extern "C" fn(c_uint, c_int, c_int, c_int)>, _poll_ms: c_int) {
    set_callback(|c| c.joystick = f)
}
#[no_mangle]
pub extern "C" fn glutMenuStatusFunc(f: Option<unsafe extern "C" fn(c_int, c_int, c_int)>) {
    set_callback(|c| c.menu_status = f)
}
#[no_mangle]
pub extern "C" fn glutMenuStateFunc(f: Option<unsafe extern "C" fn(c_int)>) {
    set_callback(|c| c.menu_state = f)
}

#[no_mangle]
pub extern "C" fn glutIdleFunc(f: Option<unsafe extern "C" fn()>) {
    guarded(|| glut().idle = f)
}

/// glutTimerFunc: fires `ms` virtual milliseconds from now.
#[no_mangle]
pub extern "C" fn glutTimerFunc(ms: c_uint, f: Option<unsafe extern "C" fn(c_int)>, value: c_int) {
    guarded(|| {
        let mut g = glut();
        let seq = g.timer_seq;
        g.timer_seq += 1;
        let due_ms = g.clock_ms + ms as u64;
        g.timers.push(Timer { due_ms, seq, func: f, value });
    })
}

// Menus: a headless window has no pointer to open them, so they are accepted and numbered
// but never shown.

#[no_mangle]
pub extern "C" fn glutCreateMenu(_f: Option<unsafe extern "C" fn(c_int)>) -> c_int {
    guarded(|| {
        let mut g = glut();
        let id = g.next_menu_id;
        g.next_menu_id += 1;
        g.current_menu = id;
        id
    })
}
#[no_mangle]
pub extern "C" fn glutDestroyMenu(_menu: c_int) {}
#[no_mangle]
pub extern "C" fn glutGetMenu() -> c_int {
    guarded(|| glut().current_menu)
}
#[no_mangle]
pub extern "C" fn glutSetMenu(menu: c_int) {
    guarded(|| glut().current_menu = menu)
}
#[no_mangle]
pub unsafe extern "C" fn glutAddMenuEntry(_label: *const c_char, _value: c_int) {}
#[no_mangle]
pub unsafe extern "C" fn glutAddSubMenu(_label: *const c_char, _submenu: c_int) {}
#[no_mangle]
pub unsafe extern "C" fn glutChangeToMenuEntry(_item: c_int, _label: *const c_char, _value: c_int) {}
#[no_mangle]
pub unsafe extern "C" fn glutChangeToSubMenu(_item: c_int, _label: *const c_char, _submenu: c_int) {}
#[no_mangle]
pub extern "C" fn glutRemoveMenuItem(_item: c_int) {}
#[no_mangle]
pub extern "C" fn glutAttachMenu(_button: c_int) {}
#[no_mangle]
pub extern "C" fn glutDetachMenu(_button: c_int) {}
#[no_mangle]
pub extern "C" fn glutSetMenuData(_data: *mut c_void) {}
