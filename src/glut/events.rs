//! Input events, delivered as freeglut delivers them: to the callbacks of the window under the
//! pointer (a subwindow when the pointer is over one), with that window current and its GL
//! context current, coordinates in that window (top-left origin, y down), and
//! glutGetModifiers answering during keyboard, special, mouse and motion callbacks.
//!
//! Events come from the input script of a headless run (`super::script`) or from a real
//! window system; both hand each one to [`deliver`], addressed to a top-level window with the
//! pointer position in that window's coordinates. GLUT finds the subwindow it belongs to, keeps
//! the pointer state (which buttons are held, which window holds the pointer grab while they
//! are, which window was told the pointer entered it), and calls the callbacks.

use super::enums::*;
use super::menus::{self, Pick};
use super::{glut, Glut};
use crate::gl::report_once;
use std::os::raw::c_int;

/// One thing that happened, as a window system reports it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event {
    /// A key with a character: its ASCII code (control characters included: Escape is 27,
    /// ctrl+a is 1, as X11 gives them). `repeat` marks a key held down: it is dropped when key
    /// repeat is off (glutSetKeyRepeat) or ignored by the window (glutIgnoreKeyRepeat).
    Key { code: u8, down: bool, repeat: bool },
    /// A key without a character, by its GLUT_KEY_* code.
    Special { key: c_int, down: bool, repeat: bool },
    /// A mouse button: 0 left, 1 middle, 2 right; 3 and 4 are the wheel's two directions.
    Button { button: c_int, down: bool },
    /// One notch of the wheel: +1 away from the user (button 3), -1 towards (button 4). With a
    /// glutMouseWheelFunc it gets (0, direction, x, y); otherwise the mouse callback gets the
    /// button pressed and released, as freeglut does on X11.
    Wheel { direction: c_int },
    /// The pointer moved to the event's position: glutMotionFunc while a button is held,
    /// glutPassiveMotionFunc otherwise.
    Motion,
    /// The pointer entered the window (at the event's position) or left it.
    Entry { entered: bool },
    /// The window system resized the top-level window: the framebuffer follows, then the
    /// reshape callback runs and the window is redisplayed.
    Reshape { width: c_int, height: c_int },
    /// The window system's close button: the close callback, then what
    /// glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE) asks for.
    Close,
    /// A headless menu choice: opens the menu attached to `button` of the window under the
    /// pointer and picks the entry whose value is `value` (searching its submenus too).
    MenuChoice { button: c_int, value: c_int },
    /// The open menu closes, with an entry picked or not (a window system drawing the menu
    /// sends this after a button press opened it).
    MenuSelect { pick: Option<Pick> },
}

/// An event addressed to a top-level window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputEvent {
    /// The GLUT id of the top-level window it happened in.
    pub window: c_int,
    /// Where the pointer is, in the top-level window's pixels (top-left origin). None keeps
    /// the pointer where the last event put it (keys typed without moving the mouse).
    pub position: Option<(c_int, c_int)>,
    /// GLUT_ACTIVE_SHIFT, GLUT_ACTIVE_CTRL and GLUT_ACTIVE_ALT held during the event.
    pub modifiers: c_int,
    pub event: Event,
}

/// The pointer and keyboard state GLUT keeps between events.
pub struct InputState {
    /// The modifiers of the input callback running now; None outside input callbacks.
    modifiers: Option<c_int>,
    /// glutSetKeyRepeat (GLUT_KEY_REPEAT_ON, OFF or DEFAULT).
    pub key_repeat: c_int,
    pointer: Pointer,
    /// Events GLUT itself caused (a headless glutWarpPointer's motion), delivered before the
    /// next input, as a window system reports them.
    queued: Vec<InputEvent>,
}

struct Pointer {
    /// The top-level window the pointer was last in, and where in it.
    top: c_int,
    position: (c_int, c_int),
    /// The buttons held, a bit each.
    buttons: u32,
    /// The window a held button was pressed in: it gets the pointer's events until every
    /// button is released (X11's implicit grab), wherever the pointer goes.
    grab: Option<c_int>,
    /// The window under the pointer that was told the pointer entered it.
    hover: Option<c_int>,
}

impl InputState {
    pub const fn new() -> InputState {
        InputState {
            modifiers: None,
            key_repeat: GLUT_KEY_REPEAT_DEFAULT,
            pointer: Pointer { top: 0, position: (0, 0), buttons: 0, grab: None, hover: None },
            queued: Vec::new(),
        }
    }
}

/// Delivers `event` to the callbacks of the window it concerns. An event that reaches no
/// callback is not an error; one that cannot be carried out says why (a menu choice on a
/// button with no menu, an unknown window), for the input script to report with its line.
pub fn deliver(event: InputEvent) -> Result<(), String> {
    let InputEvent { window: top, position, modifiers, event } = event;
    if !glut().window_ref(top).is_some_and(|w| w.parent.is_none()) {
        return Err(format!("there is no top-level window {top}"));
    }
    match event {
        Event::Reshape { width, height } => reshape(top, width, height),
        Event::Close => super::window::close_by_window_system(top),
        Event::Entry { entered: false } => leave(top),
        Event::MenuSelect { pick } => {
            let at = pointer_target(top, position).1;
            menus::close(pick, at);
        }
        Event::MenuChoice { button, value } => return choose_from_menu(top, position, button, value),
        Event::Entry { entered: true } => {
            move_pointer(top, position);
        }
        Event::Motion => motion(top, position, modifiers),
        Event::Button { button, down } => self::button(top, position, modifiers, button, down),
        Event::Wheel { direction } => {
            let button = if direction >= 0 { 3 } else { 4 };
            self::button(top, position, modifiers, button, true);
            self::button(top, position, modifiers, button, false);
        }
        Event::Key { code, down, repeat } => key(top, position, modifiers, KeyKind::Ascii(code), down, repeat),
        Event::Special { key: code, down, repeat } => key(top, position, modifiers, KeyKind::Special(code), down, repeat),
    }
    Ok(())
}

/// Queues `event` for [`deliver_queued`].
pub fn queue(event: InputEvent) {
    glut().input.queued.push(event);
}

/// Delivers the events [`queue`] was given, in order; whether there were any.
pub fn deliver_queued() -> bool {
    let queued = std::mem::take(&mut glut().input.queued);
    for event in &queued {
        if let Err(e) = deliver(*event) {
            report_once(&format!("an event GLUT made was lost: {e}"));
        }
    }
    !queued.is_empty()
}

/// glutGetModifiers: the modifiers of the input event being delivered; outside an input
/// callback, 0 with a warning, as freeglut answers.
pub fn modifiers() -> c_int {
    match glut().input.modifiers {
        Some(m) => m,
        None => {
            report_once("glutGetModifiers was called outside an input callback: it returns 0");
            0
        }
    }
}

/// glutIgnoreKeyRepeat: for the current window.
pub fn ignore_key_repeat(ignore: c_int) {
    if let Some(w) = glut().current() {
        w.ignore_key_repeat = ignore != 0;
    }
}

/// glutSetKeyRepeat: for every window.
pub fn set_key_repeat(mode: c_int) {
    if matches!(mode, GLUT_KEY_REPEAT_OFF | GLUT_KEY_REPEAT_ON | GLUT_KEY_REPEAT_DEFAULT) {
        glut().input.key_repeat = mode;
    }
}

/// Makes window `id` the current window with its context current; 0 leaves no window and no
/// context current.
pub fn make_window_current(id: c_int) {
    let mut g = glut();
    if id == 0 {
        g.current_window = 0;
        if let Some(backend) = g.backend.as_mut() {
            backend.release_current();
        }
    } else {
        g.make_current(id);
    }
}

/// Runs an input callback of `window`: the window and its context current, and the event's
/// modifiers answering glutGetModifiers meanwhile.
fn run_input_callback(window: c_int, modifiers: c_int, f: impl FnOnce()) {
    make_window_current(window);
    let saved = glut().input.modifiers.replace(modifiers);
    f();
    glut().input.modifiers = saved;
}

/// The deepest shown window of `top`'s tree under `position` (in `top`'s coordinates).
fn window_at(g: &Glut, id: c_int, (x, y): (c_int, c_int)) -> Option<c_int> {
    let w = g.window_ref(id)?;
    if x < 0 || y < 0 || x >= w.size.0 || y >= w.size.1 {
        return None;
    }
    // The last child created (or raised) lies on top.
    let children = g.children(id);
    let hit = children.iter().rev().filter(|&&c| g.window_ref(c).is_some_and(|c| c.shown)).find_map(|&child| {
        let (cx, cy) = g.window_ref(child)?.position;
        window_at(g, child, (x.saturating_sub(cx), y.saturating_sub(cy)))
    });
    Some(hit.unwrap_or(id))
}

/// Where window `id`'s top-left corner lies in its top-level window.
pub fn origin_in_top(g: &Glut, id: c_int) -> (c_int, c_int) {
    let mut origin: (c_int, c_int) = (0, 0);
    let mut at = g.window_ref(id);
    while let Some(w) = at.filter(|w| w.parent.is_some()) {
        origin = (origin.0.saturating_add(w.position.0), origin.1.saturating_add(w.position.1));
        at = w.parent.and_then(|p| g.window_ref(p));
    }
    origin
}

/// The window the pointer's events go to now (the grab, the window entered last, or the
/// top-level window) and the pointer position in it, without moving the pointer.
fn pointer_target(top: c_int, position: Option<(c_int, c_int)>) -> (c_int, (c_int, c_int)) {
    let g = glut();
    let pointer = &g.input.pointer;
    let at = position.unwrap_or(if pointer.top == top { pointer.position } else { (0, 0) });
    let target = pointer.grab.or(pointer.hover).filter(|&w| g.top_level_of(w) == Some(top)).unwrap_or(top);
    let origin = origin_in_top(&g, target);
    // Saturating: a program may place a subwindow anywhere an int reaches.
    (target, (at.0.saturating_sub(origin.0), at.1.saturating_sub(origin.1)))
}

/// Moves the pointer to `position` in `top` (None: where it is); when it crosses into
/// another window (and no button holds a grab), the window left and the window entered get
/// their entry callbacks. Returns the window the pointer's events go to, and the position in it.
fn move_pointer(top: c_int, position: Option<(c_int, c_int)>) -> (c_int, (c_int, c_int)) {
    let crossing = {
        let mut g = glut();
        if let Some(p) = position {
            g.input.pointer.top = top;
            g.input.pointer.position = p;
        }
        let at = g.input.pointer.position;
        let under = if g.input.pointer.top == top { window_at(&g, top, at) } else { None };
        let pointer = &mut g.input.pointer;
        if pointer.grab.is_none() && position.is_some() && under != pointer.hover {
            Some((std::mem::replace(&mut pointer.hover, under), under))
        } else {
            None
        }
    };
    if let Some((left, entered)) = crossing {
        left.into_iter().for_each(|w| entry(w, GLUT_LEFT));
        entered.into_iter().for_each(|w| entry(w, GLUT_ENTERED));
    }
    pointer_target(top, None)
}

fn entry(window: c_int, state: c_int) {
    let callback = glut().window_ref(window).and_then(|w| w.callbacks.entry);
    if let Some(f) = callback {
        make_window_current(window);
        // SAFETY: the program's own callback.
        unsafe { f(state) };
    }
}

/// The pointer left the top-level window: the window it was in is told.
fn leave(top: c_int) {
    let left = {
        let mut g = glut();
        let pointer = &mut g.input.pointer;
        if pointer.top != top {
            return;
        }
        pointer.hover.take()
    };
    left.into_iter().for_each(|w| entry(w, GLUT_LEFT));
}

fn motion(top: c_int, position: Option<(c_int, c_int)>, modifiers: c_int) {
    let (target, (x, y)) = move_pointer(top, position);
    let callback = {
        let g = glut();
        if g.menus.open.is_some() {
            // The open menu follows the pointer (the window system highlights its entries).
            return;
        }
        let held = g.input.pointer.buttons != 0;
        g.window_ref(target).and_then(|w| if held { w.callbacks.motion } else { w.callbacks.passive_motion })
    };
    if let Some(f) = callback {
        // SAFETY: the program's own callback.
        run_input_callback(target, modifiers, || unsafe { f(x, y) });
    }
}

fn button(top: c_int, position: Option<(c_int, c_int)>, modifiers: c_int, button: c_int, down: bool) {
    let (target, (x, y)) = move_pointer(top, position);
    if glut().menus.open.is_some() {
        // A press while a menu is open closes it without a choice; releases go to the menu.
        if down {
            menus::close(None, (x, y));
        }
        return;
    }
    let menu = {
        let g = glut();
        let w = g.window_ref(target);
        let menu = usize::try_from(button).ok().and_then(|b| w.and_then(|w| w.menus.get(b).copied())).unwrap_or(0);
        let inside = w.is_some_and(|w| x >= 0 && y >= 0 && x < w.size.0 && y < w.size.1);
        (down && menu != 0 && inside).then_some(menu)
    };
    if let Some(menu) = menu {
        menus::open(target, menu, (x, y));
        return;
    }
    let bit = 1u32.checked_shl(button as u32).unwrap_or(0);
    let callbacks = {
        let mut g = glut();
        let pointer = &mut g.input.pointer;
        if down {
            pointer.buttons |= bit;
            pointer.grab.get_or_insert(target);
        } else {
            pointer.buttons &= !bit;
            if pointer.buttons == 0 {
                pointer.grab = None;
            }
        }
        g.window_ref(target).map(|w| (w.callbacks.mouse, w.callbacks.mouse_wheel))
    };
    let Some((mouse, wheel)) = callbacks else { return };
    let state = if down { GLUT_DOWN } else { GLUT_UP };
    // SAFETY (both): the program's own callbacks.
    match (wheel, button) {
        (Some(f), 3 | 4) if down => run_input_callback(target, modifiers, || unsafe { f(0, if button == 3 { 1 } else { -1 }, x, y) }),
        (Some(_), 3 | 4) => {}
        _ => {
            if let Some(f) = mouse {
                run_input_callback(target, modifiers, || unsafe { f(button, state, x, y) });
            }
        }
    }
}

#[derive(Clone, Copy)]
enum KeyKind {
    Ascii(u8),
    Special(c_int),
}

fn key(top: c_int, position: Option<(c_int, c_int)>, modifiers: c_int, kind: KeyKind, down: bool, repeat: bool) {
    let (target, (x, y)) = move_pointer(top, position);
    let callbacks = {
        let g = glut();
        let Some(w) = g.window_ref(target) else { return };
        if repeat && (g.input.key_repeat == GLUT_KEY_REPEAT_OFF || w.ignore_key_repeat) {
            return;
        }
        let c = &w.callbacks;
        if down { (c.keyboard, c.special) } else { (c.keyboard_up, c.special_up) }
    };
    // SAFETY (both): the program's own callbacks.
    match (kind, callbacks) {
        (KeyKind::Ascii(code), (Some(f), _)) => run_input_callback(target, modifiers, || unsafe { f(code, x, y) }),
        (KeyKind::Special(code), (_, Some(f))) => run_input_callback(target, modifiers, || unsafe { f(code, x, y) }),
        _ => {}
    }
}

/// The window system resized top-level window `top`: its framebuffer takes the new size, its
/// reshape callback runs (glViewport by default) with it current, and it and its parent are
/// redisplayed; the current window is restored afterwards, as in freeglut. The same size
/// again changes nothing.
fn reshape(top: c_int, width: c_int, height: c_int) {
    let size = (width.max(1), height.max(1));
    let changed = {
        let mut g = glut();
        let Some(w) = g.window(top) else { return };
        let changed = w.size != size && super::window::resize_surface(w, size);
        if changed {
            w.needs_redisplay = true;
        }
        changed.then_some((w.callbacks, g.current_window))
    };
    if let Some((callbacks, saved)) = changed {
        make_window_current(top);
        super::mainloop::reshape(&callbacks, size.0, size.1);
        make_window_current(saved);
    }
}

/// A headless menu choice: the menu attached to `button` of the window under the pointer
/// opens there, and the entry with `value` is picked.
fn choose_from_menu(top: c_int, position: Option<(c_int, c_int)>, button: c_int, value: c_int) -> Result<(), String> {
    let (target, at) = move_pointer(top, position);
    let (menu, pick) = {
        let g = glut();
        let menu = usize::try_from(button).ok().and_then(|b| g.window_ref(target)?.menus.get(b).copied()).unwrap_or(0);
        (menu, g.menus.find_value(menu, value))
    };
    if menu == 0 {
        return Err(format!("window {target} has no menu attached to {}", button_name(button)));
    }
    let Some(pick) = pick else {
        return Err(format!("the menu on {} of window {target} has no entry with value {value}", button_name(button)));
    };
    if glut().menus.open.is_some() {
        menus::close(None, at);
    }
    menus::open(target, menu, at);
    menus::close(Some(pick), at);
    Ok(())
}

/// "the right button", for messages.
pub fn button_name(button: c_int) -> String {
    match button {
        GLUT_LEFT_BUTTON => "the left button".into(),
        GLUT_MIDDLE_BUTTON => "the middle button".into(),
        GLUT_RIGHT_BUTTON => "the right button".into(),
        b => format!("button {b}"),
    }
}
