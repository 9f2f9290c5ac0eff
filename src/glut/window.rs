//! Window creation, sizing and redisplay requests.

use super::backend::{Backend, GlintBackend};
use super::callbacks::Callbacks;
use super::{glut, Window};

/// The backend GLINT_BACKEND asks for (glint's own unless the reference backend is chosen);
/// when it cannot be had, the run ends with status 2 and the reason.
fn backend_from_env() -> Box<dyn Backend> {
    match crate::reference::backend_from_env(|| Box::new(GlintBackend)) {
        Ok(backend) => backend,
        Err(e) => {
            eprintln!("glint: {e}");
            unsafe { libc::_exit(2) }
        }
    }
}

/// glutCreateWindow: the first window gets a GL context of its size; its id is returned.
pub fn create_window(title: String) -> i32 {
    let mut g = glut();
    let id = g.windows.iter().map(|w| w.id).max().unwrap_or(0) + 1;
    let size = g.init_size;
    let position = g.init_position;
    if g.windows.is_empty() {
        let mut backend = g.backend.take().unwrap_or_else(backend_from_env);
        if let Err(e) = backend.create_context(size.0.max(1) as u32, size.1.max(1) as u32) {
            eprintln!("glint: cannot create a {} context: {e}", backend.name());
            drop(g);
            super::mainloop::finish_and_exit(2);
        }
        g.backend = Some(backend);
    } else {
        crate::gl::report_once("glint draws only the first window; later windows are kept but not drawn");
    }
    g.windows.push(Window { id, title, position, size, callbacks: Callbacks::default(), needs_redisplay: true, reshape_pending: false });
    g.current_window = id;
    id
}

/// glutReshapeWindow: the surface takes the new size at once and the reshape callback runs
/// before the next display.
pub fn reshape_window(width: i32, height: i32) {
    let mut g = glut();
    let main_id = g.windows.first().map(|w| w.id);
    let current = g.current_window;
    let Some(w) = g.current() else { return };
    w.size = (width.max(1), height.max(1));
    w.reshape_pending = true;
    w.needs_redisplay = true;
    let size = w.size;
    if main_id == Some(current) {
        if let Some(b) = g.backend.as_mut() {
            if let Err(e) = b.resize(size.0 as u32, size.1 as u32) {
                eprintln!("glint: cannot resize the window: {e}");
            }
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
