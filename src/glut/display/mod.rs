//! Real windows where a display exists: a program run directly (`./light`) with DISPLAY or
//! WAYLAND_DISPLAY set shows each top-level GLUT window on the screen, with every frame it
//! presents, and gets the window system's keys, mouse, resizes and close requests as GLUT
//! events. GLINT_HEADLESS=1 (which `glint run` sets unless given `--window`) or no display
//! keeps the run headless, as before; both run the same GLUT, only where frames go and where
//! events come from differ.
//!
//! The connection lives on the thread that uses GLUT (winit's loop is not Send), and every call
//! into the window system is guarded: when it fails or panics, glint says so in one line and the
//! run goes on headless.

pub mod keys;
pub mod menu;
pub mod picture;
pub mod screen;

use super::events::{self, Event, InputEvent};
use super::menus::{self, MenuView, Pick};
use crate::gl::report_once;
use crate::image::RgbaImage;
use menu::{Outcome, OpenMenu};
use picture::Picture;
use screen::{Screen, Shown};
use std::cell::RefCell;
use std::os::raw::c_int;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Whether windows go to a screen, decided at the first GLUT call that asks.
enum Choice {
    Undecided,
    Headless,
    Windowed { screen: Screen, started: Instant },
}

thread_local! {
    static CHOICE: RefCell<Choice> = const { RefCell::new(Choice::Undecided) };
}

/// Whether the run went to a screen, for the exit handlers: the C library destroys the
/// thread's locals (the screen with them) before it runs them.
static ON_SCREEN: AtomicBool = AtomicBool::new(false);

/// Whether the environment asks for windows: a display is named and GLINT_HEADLESS is not set
/// (to anything but 0).
fn display_wanted() -> bool {
    let set = |name: &str| std::env::var_os(name).is_some_and(|v| !v.is_empty());
    let headless = std::env::var_os("GLINT_HEADLESS").is_some_and(|v| !v.is_empty() && v != "0");
    !headless && (set("DISPLAY") || set("WAYLAND_DISPLAY"))
}

/// Runs `f` on the screen, when windows go to one. A panic in the window system ends the
/// windowed run: glint says so once and goes on headless.
fn with_screen<R>(f: impl FnOnce(&mut Screen) -> R) -> Option<R> {
    let on_screen = CHOICE.try_with(|choice| {
        let mut choice = choice.try_borrow_mut().ok()?;
        if matches!(*choice, Choice::Undecided) {
            *choice = decide();
        }
        let Choice::Windowed { screen, .. } = &mut *choice else { return None };
        match catch_unwind(AssertUnwindSafe(|| f(screen))) {
            Ok(result) => Some(result),
            Err(_) => {
                eprintln!("glint: the window system failed; going on without a window");
                ON_SCREEN.store(false, Ordering::Relaxed);
                *choice = Choice::Headless;
                None
            }
        }
    });
    let result = on_screen.ok().flatten();
    if result.is_some() {
        ON_SCREEN.store(true, Ordering::Relaxed);
    }
    result
}

fn decide() -> Choice {
    if !display_wanted() {
        return Choice::Headless;
    }
    match catch_unwind(Screen::connect) {
        Ok(Ok(screen)) => Choice::Windowed { screen, started: Instant::now() },
        Ok(Err(e)) => fall_back(&e),
        Err(_) => fall_back("the window system panicked"),
    }
}

fn fall_back(reason: &str) -> Choice {
    ON_SCREEN.store(false, Ordering::Relaxed);
    eprintln!("glint: cannot open a window on the display ({reason}); running headless");
    Choice::Headless
}

/// Gives up the screen after a failure, with one line saying why.
fn give_up(reason: &str) {
    let _ = CHOICE.try_with(|choice| {
        if let Ok(mut choice) = choice.try_borrow_mut() {
            *choice = fall_back(reason);
        }
    });
}

/// Whether GLUT's windows are shown on a screen (were, once the program is ending).
pub fn windowed() -> bool {
    with_screen(|_| ()).is_some() || ON_SCREEN.load(Ordering::Relaxed)
}

/// Milliseconds since the screen was opened: GLUT's clock in a window is real time.
pub fn elapsed_ms() -> Option<u64> {
    if !windowed() {
        return None;
    }
    let started = CHOICE.try_with(|c| match &*c.try_borrow().ok()? {
        Choice::Windowed { started, .. } => Some(*started),
        _ => None,
    });
    started.ok().flatten().map(|at| at.elapsed().as_millis() as u64)
}

/// Shows top-level GLUT window `id` on the screen. When the window system refuses, the run goes
/// on headless.
pub fn open_window(id: c_int, title: &str, position: (c_int, c_int), size: (c_int, c_int)) {
    if let Some(Err(e)) = with_screen(|screen| screen.open_window(id, title, position, size)) {
        give_up(&e);
    }
}

pub fn close_window(id: c_int) {
    with_screen(|screen| screen.close_window(id));
}

/// Runs `f` on window `id`'s screen window, if it has one.
fn with_shown<R>(id: c_int, f: impl FnOnce(&mut Shown) -> R) -> Option<R> {
    with_screen(|screen| screen.window(id).map(f)).flatten()
}

/// Shows `frame` (rows top first) in window `id`, until the next.
pub fn show(id: c_int, frame: &RgbaImage) {
    let failed = with_shown(id, |shown| {
        shown.picture = Picture::from_image(frame);
        shown.redraw().err()
    });
    if let Some(Some(e)) = failed {
        crate::gl::report_once(&format!("cannot draw window {id}: {e}"));
    }
}

pub fn set_title(id: c_int, title: &str) {
    with_shown(id, |shown| shown.set_title(title));
}

/// glutReshapeWindow on a screen: the window system is asked, and the reshape follows.
pub fn request_size(id: c_int, size: (c_int, c_int)) {
    with_shown(id, |shown| shown.request_size(size));
}

pub fn set_position(id: c_int, position: (c_int, c_int)) {
    with_shown(id, |shown| shown.set_position(position));
}

/// The size of the screen window `id` is on, or of the screen any window is on (None: none
/// is shown).
pub fn screen_size(id: c_int) -> Option<(c_int, c_int)> {
    with_screen(|screen| {
        let size = screen.window(id).and_then(|shown| shown.monitor_size());
        size.or_else(|| screen.windows().find_map(|shown| shown.monitor_size()))
    })
    .flatten()
}

/// glutFullScreen, glutLeaveFullScreen: window `id` asks to fill its screen, or to be back at
/// `size` and `position`.
pub fn set_full_screen(id: c_int, on: bool, size: (c_int, c_int), position: (c_int, c_int)) {
    with_shown(id, |shown| shown.set_full_screen(on, size, position));
}

pub fn set_cursor(id: c_int, cursor: c_int) {
    with_shown(id, |shown| shown.set_cursor(cursor));
}

/// glutWarpPointer in top-level window `id` (`at` in its pixels): whether a screen moved the
/// pointer, whose motion then comes as an event of the window system's.
pub fn warp_pointer(id: c_int, at: (c_int, c_int)) -> bool {
    match with_shown(id, |shown| shown.warp_pointer(at)) {
        Some(Ok(())) => true,
        Some(Err(e)) => {
            report_once(&format!("glutWarpPointer: the window system cannot move the pointer: {e}"));
            true
        }
        None => false,
    }
}

/// What happened on the screen since the last call, waiting up to `timeout` (None: until
/// something happens). Empty when headless.
pub fn pump(timeout: Option<Duration>) -> Vec<InputEvent> {
    with_screen(|screen| screen.pump(timeout)).unwrap_or_default()
}


/// Where GLUT's completed frames go in a windowed run: each top-level window's picture (with
/// its subwindows) to its window on the screen.
pub struct ScreenSink;

impl super::capture::FrameSink for ScreenSink {
    fn show(&mut self, window: i32, picture: &RgbaImage) {
        show(window, picture);
    }
}

/// Delivers what happened on the screen since the last call to GLUT, waiting up to `timeout`
/// for something to happen (None: until something does); GLUT's clock is then the real time.
/// Whether anything happened.
pub fn dispatch(timeout: Option<Duration>) -> bool {
    let inputs = pump(timeout);
    let happened = !inputs.is_empty();
    inputs.into_iter().for_each(deliver);
    if let Some(ms) = elapsed_ms() {
        let mut g = super::glut();
        g.clock_ms = g.clock_ms.max(ms);
    }
    happened
}

/// Waits for the screen's events until GLUT's clock reaches `until_ms` (a timer due then), or
/// until something happens when there is no timer.
pub fn wait(until_ms: Option<u64>) {
    let now = elapsed_ms().unwrap_or(0);
    dispatch(until_ms.map(|due| Duration::from_millis(due.saturating_sub(now))));
}

/// GLUT's clock now: real time on a screen (moving on within a callback too), the virtual
/// clock headless.
pub fn now_ms(virtual_ms: u64) -> u64 {
    elapsed_ms().map_or(virtual_ms, |real| real.max(virtual_ms))
}

/// Hands one input to GLUT's event model, unless an open menu takes it; a button press that
/// opens a menu shows it.
fn deliver(input: InputEvent) {
    if menu_took(input) {
        return;
    }
    send(input, input.event);
    if matches!(input.event, Event::Button { down: true, .. }) {
        show_opened_menu(input);
    }
}

/// Delivers `event` where and when `input` happened.
fn send(input: InputEvent, event: Event) {
    if let Err(e) = events::deliver(InputEvent { event, ..input }) {
        report_once(&format!("an event of window {} was lost: {e}", input.window));
    }
}

/// When GLUT opened a menu on the window, glint draws it there, at the pointer.
fn show_opened_menu(input: InputEvent) {
    let Some((_, view)) = menus::snapshot() else { return };
    let at = input.position.unwrap_or((0, 0));
    with_shown(input.window, |shown| {
        shown.menu = OpenMenu::open(menu::MenuTree::from_view(&view), at, shown.size());
        redraw(shown);
    });
}

/// Pointer events go to the menu open on the window (others pass): it follows the pointer, and
/// a choice, or a press outside it, closes it in GLUT too. A menu GLUT closed by itself
/// (glutDestroyMenu) goes from the screen.
fn menu_took(input: InputEvent) -> bool {
    let open_in_glut = super::glut().menus.open.is_some();
    let at = input.position.unwrap_or((0, 0));
    let outcome = with_shown(input.window, |shown| {
        if !open_in_glut && shown.menu.take().is_some() {
            redraw(shown);
        }
        let menu = shown.menu.as_mut()?;
        let outcome = match input.event {
            Event::Motion => menu.pointer_moved(at),
            Event::Button { button, down } if button < 3 => menu.button(down, at),
            _ => return None,
        };
        match outcome {
            Outcome::Open { redraw: false } => {}
            Outcome::Open { redraw: true } => redraw(shown),
            Outcome::Chosen { .. } | Outcome::Closed => {
                shown.menu = None;
                redraw(shown);
            }
        }
        Some(outcome)
    });
    match outcome.flatten() {
        None => false,
        Some(Outcome::Open { .. }) => true,
        Some(Outcome::Chosen { menu, item }) => {
            send(input, Event::MenuSelect { pick: Some(Pick { menu, item }) });
            true
        }
        Some(Outcome::Closed) => {
            send(input, Event::MenuSelect { pick: None });
            true
        }
    }
}

fn redraw(shown: &mut Shown) {
    if let Err(e) = shown.redraw() {
        report_once(&format!("cannot draw window {}: {e}", shown.glut_id));
    }
}

impl menu::MenuTree {
    /// The menus of a GLUT menu as the pop-up shows them, the menu itself first and each
    /// submenu after, in the order their entries come.
    pub fn from_view(view: &MenuView) -> menu::MenuTree {
        let mut tree = menu::MenuTree { menus: Vec::new() };
        add_view(&mut tree, view);
        tree
    }
}

/// Adds `view` and its submenus to `tree`; returns its index there.
fn add_view(tree: &mut menu::MenuTree, view: &MenuView) -> usize {
    let index = tree.menus.len();
    tree.menus.push(menu::Menu { id: view.id, items: Vec::new() });
    for item in &view.items {
        let action = match &item.submenu {
            Some(sub) => menu::Action::Submenu(add_view(tree, sub)),
            None => menu::Action::Entry,
        };
        tree.menus[index].items.push(menu::Item { label: item.label.clone(), action });
    }
    index
}

#[cfg(test)]
mod tests {
    use super::menus::ItemView;
    use super::*;

    fn entry(label: &str) -> ItemView {
        ItemView { label: label.into(), submenu: None }
    }

    #[test]
    fn a_menu_and_its_submenus_become_the_pop_up_tree() {
        let colours = MenuView { id: 2, items: vec![entry("Red"), entry("Blue")] };
        let view = MenuView { id: 1, items: vec![entry("Reset"), ItemView { label: "Colour".into(), submenu: Some(colours) }, entry("Quit")] };
        let tree = menu::MenuTree::from_view(&view);
        let ids: Vec<i32> = tree.menus.iter().map(|m| m.id).collect();
        assert_eq!(ids, vec![1, 2]);
        let actions: Vec<&menu::Action> = tree.menus[0].items.iter().map(|i| &i.action).collect();
        assert_eq!(actions, vec![&menu::Action::Entry, &menu::Action::Submenu(1), &menu::Action::Entry]);
        assert_eq!(tree.menus[1].items[1].label, "Blue");
    }
}
