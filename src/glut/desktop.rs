//! What the desktop does for a window beyond drawing it: full screen, the cursor's shape, and
//! moving the pointer. In a window the window system is asked; headless, GLUT does what a
//! display would show: a full-screen window takes the (virtual) screen's size, and a warped
//! pointer's motion reaches the program with the next events.

use super::events::{self, Event, InputEvent};
use super::glut;
use std::os::raw::c_int;

/// glutFullScreen (`on`) and glutLeaveFullScreen: a top-level window fills the screen, and
/// goes back to the size and place it had; the reshape follows, as a window system's would.
/// A subwindow, or a window already so, is left alone.
pub fn set_full_screen(on: bool) {
    let mut g = glut();
    let Some(id) = g.current().filter(|w| w.parent.is_none() && w.full_screen.is_some() != on).map(|w| w.id) else { return };
    let screen = super::display::screen_size(id).unwrap_or(super::SCREEN_SIZE);
    let Some(w) = g.window(id) else { return };
    let back = (w.size, w.position);
    let (size, position) = w.full_screen.unwrap_or((screen, (0, 0)));
    if !super::window::resize_surface(w, size) {
        return;
    }
    w.full_screen = on.then_some(back);
    w.position = position;
    w.reshape_pending = true;
    w.needs_redisplay = true;
    super::display::set_full_screen(id, on, size, position);
}

/// glutFullScreenToggle.
pub fn toggle_full_screen() {
    let on = glut().current().is_some_and(|w| w.full_screen.is_some());
    set_full_screen(!on);
}

/// glutSetCursor: remembered for glutGet(GLUT_WINDOW_CURSOR), and shown by a top-level
/// window on a screen.
pub fn set_cursor(cursor: c_int) {
    let mut g = glut();
    let Some(w) = g.current() else { return };
    w.cursor = cursor;
    if w.parent.is_none() {
        super::display::set_cursor(w.id, cursor);
    }
}

/// glutWarpPointer: the pointer goes to (`x`, `y`) in the current window.
pub fn warp_pointer(x: c_int, y: c_int) {
    let (top, at) = {
        let g = glut();
        let Some(top) = g.top_level_of(g.current_window) else { return };
        let origin = events::origin_in_top(&g, g.current_window);
        (top, (origin.0.saturating_add(x), origin.1.saturating_add(y)))
    };
    if !super::display::warp_pointer(top, at) {
        events::queue(InputEvent { window: top, position: Some(at), modifiers: 0, event: Event::Motion });
    }
}
