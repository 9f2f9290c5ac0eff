//! Windows: creation (each with a GL context of its own), the current window, sizing,
//! destruction and redisplay requests.

use super::backend::{self, Backend};
use super::callbacks::Callbacks;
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
    let size = glut().init_size;
    create(title, size)
}

/// glutCreateSubWindow. Subwindows are kept (their callbacks can be set, they have contexts of
/// their own) but, like further top-level windows, not drawn.
pub fn create_subwindow(width: i32, height: i32) -> i32 {
    create(String::new(), (width.max(1), height.max(1)))
}

/// A window of `size` with a context of its own, made the current window (as freeglut does).
/// The first window's context failing ends the run (nothing could be drawn); a later one's is
/// said, and the window is kept without one.
fn create(title: String, size: (i32, i32)) -> i32 {
    let mut g = glut();
    let id = g.windows.iter().map(|w| w.id).max().unwrap_or(0) + 1;
    let position = g.init_position;
    let mut backend = g.backend.take().unwrap_or_else(backend_from_env);
    let context = backend.create_context(size.0.max(1) as u32, size.1.max(1) as u32);
    let name = backend.name();
    g.backend = Some(backend);
    let context = match context {
        Ok(context) => Some(context),
        Err(e) if g.windows.is_empty() => {
            eprintln!("glint: cannot create a {name} context: {e}");
            drop(g);
            super::mainloop::finish_and_exit(2);
        }
        Err(e) => {
            crate::gl::report_once(&format!("cannot create a {name} context for window {id}: {e}"));
            None
        }
    };
    if !g.windows.is_empty() {
        crate::gl::report_once("glint captures only the first window; later windows draw into their own contexts, unseen");
    }
    g.windows.push(Window { id, context, title, position, size, callbacks: Callbacks::default(), needs_redisplay: true, reshape_pending: false });
    g.current_window = id;
    id
}

/// glutSetWindow: an unknown id changes nothing.
pub fn set_window(id: i32) {
    let mut g = glut();
    if g.window(id).is_some() && g.current_window != id {
        g.make_current(id);
    }
}

/// glutDestroyWindow: the window and its context go; when it was the current window, no
/// window (and no context) is current until glutSetWindow. Destroying the first window, the
/// one a headless run draws, ends the run with its frame.
pub fn destroy_window(id: i32) {
    let mut g = glut();
    if g.windows.first().map(|w| w.id) == Some(id) {
        drop(g);
        super::mainloop::finish_and_exit(0);
    }
    let Some(at) = g.windows.iter().position(|w| w.id == id) else { return };
    let window = g.windows.remove(at);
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
    let mut g = glut();
    let Some(w) = g.current() else { return };
    w.size = (width.max(1), height.max(1));
    w.reshape_pending = true;
    w.needs_redisplay = true;
    let size = w.size;
    if let Some(context) = w.context.as_mut() {
        if let Err(e) = context.resize(size.0 as u32, size.1 as u32) {
            eprintln!("glint: cannot resize the window: {e}");
        }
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
