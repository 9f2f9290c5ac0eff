//! Windows: creation (each with a GL context of its own), the current window, sizing,
//! destruction and redisplay requests.

use super::backend::{self, Backend};
use super::{glut, Glut, Window};

/// The backend GLINT_BACKEND asks for, with the GL table GLUT draws through; when either cannot
/// be had, the run ends with status 2 and the reason.
fn backend_from_env() -> Box<dyn Backend> {
    let chosen = backend::from_env().and_then(|backend| super::gl_api::gl().map(|_| backend));
    match chosen {
        Ok(backend) => backend,
        Err(e) => {
            eprintln!("glint: {e}");
            unsafe { libc::_exit(2) }
        }
    }
}

/// glutCreateWindow: a window of the glutInitWindowSize size; its id is returned.
pub fn create_window(title: String) -> i32 {
    let (size, position) = {
        let g = glut();
        (g.init_size, g.init_position)
    };
    create(title, None, position, size)
}

/// glutCreateSubWindow: a window inside `parent` at (x, y) of its parent; a negative x or y
/// counts from the parent's right or bottom edge, and a width or height of 0 or less from the
/// parent's size, as in freeglut. An unknown parent creates nothing and returns 0.
pub fn create_subwindow(parent: i32, x: i32, y: i32, width: i32, height: i32) -> i32 {
    let Some(parent_size) = glut().window_ref(parent).map(|w| w.size) else { return 0 };
    let (x, width) = place_in_parent(x, width, parent_size.0);
    let (y, height) = place_in_parent(y, height, parent_size.1);
    refuse_oversized("glutCreateSubWindow", width, height);
    create(String::new(), Some(parent), (x, y), (width, height))
}

/// One axis of a subwindow's place in its parent (freeglut's rules for negative values).
fn place_in_parent(mut at: i32, mut extent: i32, parent_extent: i32) -> (i32, i32) {
    if at < 0 {
        at = parent_extent.saturating_add(at);
        if extent > 0 {
            at = at.saturating_sub(extent);
        }
    }
    if extent < 0 {
        extent = parent_extent.saturating_sub(at).saturating_add(extent);
    }
    if extent < 0 {
        at = at.saturating_add(extent);
        extent = extent.saturating_neg();
    }
    (at, extent.max(1))
}

/// A window of `size` with a context of its own, made the current window (as freeglut does).
/// The first window's context failing ends the run (nothing could be drawn); a later one's is
/// said, and the window is kept without one.
fn create(title: String, parent: Option<i32>, position: (i32, i32), size: (i32, i32)) -> i32 {
    let mut g = glut();
    let id = g.windows.iter().map(|w| w.id).max().unwrap_or(0) + 1;
    let mut backend = g.backend.take().unwrap_or_else(backend_from_env);
    let context = backend.create_context(size.0.max(1) as u32, size.1.max(1) as u32);
    let name = backend.name();
    g.backend = Some(backend);
    let context = match context {
        Ok(context) => Some(context),
        Err(e) if g.windows.is_empty() => {
            eprintln!("glint: cannot create a {name} context: {e}");
            drop(g);
            // Status 1, as for a window larger than glint opens: freeglut too ends a program
            // whose window it cannot create with status 1.
            super::mainloop::finish_and_exit(1);
        }
        Err(e) => {
            crate::gl::report_once(&format!("cannot create a {name} context for window {id}: {e}"));
            None
        }
    };
    let mut window = Window::new(id, parent, context, position, size);
    window.title = title;
    window.double_buffered = g.display_mode & super::names::GLUT_DOUBLE != 0;
    if !window.double_buffered {
        window.presents_at_flush = window.context.as_mut().is_some_and(|c| c.present_at_flush());
    }
    g.windows.push(window);
    g.current_window = id;
    if parent.is_none() && super::display::windowed() {
        let title = g.windows.last().map(|w| w.title.clone()).unwrap_or_default();
        super::display::open_window(id, &title, position, size);
        g.sink.get_or_insert_with(|| Box::new(super::display::ScreenSink));
    }
    id
}

/// glutSetWindow: an unknown id changes nothing.
pub fn set_window(id: i32) {
    let mut g = glut();
    if g.window(id).is_some() && g.current_window != id {
        g.make_current(id);
    }
}

/// glutDestroyWindow: the window goes with its subwindows (theirs first), each after its close
/// callback (glutCloseFunc) with it current, as freeglut destroys windows; when the current
/// window goes, no window (and no context) is current until glutSetWindow. A top-level window's
/// frame is written before it goes; glutMainLoop ends when the last one has gone.
pub fn destroy_window(id: i32) {
    let top_level = glut().window_ref(id).is_some_and(|w| w.parent.is_none());
    if top_level {
        super::mainloop::write_window_before_it_goes(id);
    }
    let children = glut().children(id);
    for child in children {
        destroy_window(child);
    }
    let (close, current) = {
        let g = glut();
        let Some(window) = g.window_ref(id) else { return };
        (window.callbacks.close, g.current_window)
    };
    if let Some(f) = close {
        super::events::make_window_current(id);
        // SAFETY: the program's own callback.
        unsafe { f() };
        super::events::make_window_current(current);
    }
    let mut g = glut();
    let Some(at) = g.windows.iter().position(|w| w.id == id) else { return };
    let window = g.windows.remove(at);
    super::display::close_window(id);
    g.capture.presenting.retain(|&w| w != id);
    if g.current_window == id {
        g.current_window = 0;
        release_current(&mut g);
    }
    // Its context goes with it (released first if it is current).
    drop(window);
}

/// Leaves no context current on this thread.
fn release_current(g: &mut Glut) {
    if let Some(backend) = g.backend.as_mut() {
        backend.release_current();
    }
}

/// glutReshapeWindow: the current window's surface takes the new size at once and the reshape
/// callback runs before the next display.
pub fn reshape_window(width: i32, height: i32) {
    refuse_oversized("glutReshapeWindow", width, height);
    let mut g = glut();
    let Some(w) = g.current() else { return };
    let (id, size) = (w.id, (width.max(1), height.max(1)));
    if !resize_surface(w, size) {
        return;
    }
    w.reshape_pending = true;
    w.needs_redisplay = true;
    // On a screen the window system is asked too; its reshape, of the same size, changes nothing.
    super::display::request_size(id, size);
}

/// The widest and tallest window glint's GLUT opens: GL_MAX_VIEWPORT_DIMS, the largest
/// framebuffer a viewport can cover.
pub const MAX_WINDOW_SIZE: i32 = crate::context::state::MAX_VIEWPORT_DIM;

/// Ends the program with a message and status 1 when `call` asks for a window larger than
/// [`MAX_WINDOW_SIZE`], as freeglut ends it when the display cannot give the window asked for
/// (rather than failing to allocate its framebuffer later, which would abort).
pub fn refuse_oversized(call: &str, width: i32, height: i32) {
    if width <= MAX_WINDOW_SIZE && height <= MAX_WINDOW_SIZE {
        return;
    }
    eprintln!("glint: {call}({width}, {height}): glint's GLUT opens windows of at most {MAX_WINDOW_SIZE} x {MAX_WINDOW_SIZE} pixels");
    // SAFETY: exit() as the program itself would call it; no lock of GLUT's is held here.
    unsafe { libc::exit(1) }
}

/// Gives `window` a framebuffer of `size` (its contents undefined until drawn), leaving its
/// context current.
/// False, with a line on stderr, when the machine has no memory for the new size: the window
/// stays as it was.
pub fn resize_surface(window: &mut Window, size: (i32, i32)) -> bool {
    if let Some(context) = window.context.as_mut() {
        if let Err(e) = context.resize(size.0.max(1) as u32, size.1.max(1) as u32) {
            eprintln!("glint: cannot resize window {}: {e}", window.id);
            return false;
        }
    }
    window.size = size;
    true
}

/// The window system closed top-level window `id` (its close button): the window goes, with
/// its close callback, then glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE) decides: the program
/// exits (the default), glutMainLoop returns, or the program goes on without the window.
pub fn close_by_window_system(id: i32) {
    let action = glut().action_on_close;
    destroy_window(id);
    if action == super::names::GLUT_ACTION_EXIT {
        super::mainloop::finish_and_exit(0);
    }
    if action == super::enums::GLUT_ACTION_GLUTMAINLOOP_RETURNS {
        glut().leave_main_loop = true;
    }
}

/// glutShowWindow, glutHideWindow and glutIconifyWindow on the current window: a hidden window
/// is not drawn (nor composed into its parent's frame) and gets no pointer events; the window
/// shown is redisplayed, and the parent of a subwindow hidden too (what it covered shows).
pub fn set_shown(shown: bool) {
    let mut g = glut();
    let Some(w) = g.current() else { return };
    if w.shown == shown {
        return;
    }
    w.shown = shown;
    let parent = w.parent;
    if shown {
        w.needs_redisplay = true;
    } else if let Some(parent) = parent.and_then(|p| g.window(p)) {
        parent.needs_redisplay = true;
    }
}

/// glutPopWindow (`to_top`) and glutPushWindow: the current window goes over or under its
/// siblings.
pub fn restack(to_top: bool) {
    let mut g = glut();
    let id = g.current_window;
    let Some(at) = g.windows.iter().position(|w| w.id == id) else { return };
    let window = g.windows.remove(at);
    if to_top {
        g.windows.push(window);
    } else {
        g.windows.insert(0, window);
    }
}

/// glutPostRedisplay for the window `id` (the current window when `None`).
pub fn post_redisplay(id: Option<i32>) {
    let mut g = glut();
    let id = id.unwrap_or(g.current_window);
    if let Some(w) = g.window(id) {
        w.needs_redisplay = true;
    }
}
