//! Headless GLUT: windows without a display. A window is a GL context of the window's size;
//! glutMainLoop runs reshape, visibility and display, then idle and timer callbacks on a
//! virtual clock, and after N presented frames writes the last one to an image file and exits.

pub mod api;
pub mod args;
pub mod backend;
pub mod callbacks;
pub mod capture;
pub mod enums;
pub mod font_handles;
pub mod fonts;
pub mod fonts_glyphs;
pub mod gl_api;
pub mod mainloop;
pub mod osmesa_backend;
pub mod proc_address;
pub mod shape_calls;
pub mod shapes;
pub mod shapes_digests;
pub mod shapes_osmesa_tests;
pub mod shapes_polyhedra;
pub mod shapes_teaset_data;
pub mod teapot;
pub mod text;
pub mod window;

use backend::{Backend, WindowContext};
use callbacks::{Callbacks, Timer};
use std::sync::{Mutex, MutexGuard};

/// Display-mode bits and glutGet/glutSetOption names used here (values of freeglut_std.h and
/// freeglut_ext.h).
pub mod names {
    pub const GLUT_DOUBLE: u32 = 0x0002;
    pub const GLUT_INDEX: u32 = 0x0001;
    pub const GLUT_ACCUM: u32 = 0x0004;
    pub const GLUT_ALPHA: u32 = 0x0008;
    pub const GLUT_DEPTH: u32 = 0x0010;
    pub const GLUT_STENCIL: u32 = 0x0020;
    pub const GLUT_MULTISAMPLE: u32 = 0x0080;
    pub const GLUT_STEREO: u32 = 0x0100;
    pub const GLUT_VISIBLE: i32 = 1;
    pub const GLUT_FULLY_RETAINED: i32 = 1;
    pub const GLUT_ACTION_EXIT: i32 = 0;
    pub const GLUT_ACTION_ON_WINDOW_CLOSE: i32 = 0x01F9;
}

/// The default window size, as freeglut's.
pub const DEFAULT_WINDOW_SIZE: (i32, i32) = (300, 300);
/// The screen a headless window pretends to be on.
pub const SCREEN_SIZE: (i32, i32) = (1920, 1080);

/// One window, with a GL context of its own. Only the first window's callbacks run and only
/// its frames are captured; further windows and subwindows keep their state and draw into
/// their own contexts, so that programs run and nothing lands in the wrong window.
pub struct Window {
    pub id: i32,
    /// None only when its context could not be made (the reason was said).
    pub context: Option<Box<dyn WindowContext>>,
    pub title: String,
    pub position: (i32, i32),
    pub size: (i32, i32),
    pub callbacks: Callbacks,
    pub needs_redisplay: bool,
    /// glutReshapeWindow was called: the reshape callback runs before the next display.
    pub reshape_pending: bool,
}

/// Everything GLUT keeps.
pub struct Glut {
    pub initialized: bool,
    pub program_name: String,
    pub display_mode: u32,
    pub init_position: (i32, i32),
    pub init_size: (i32, i32),
    pub windows: Vec<Window>,
    pub current_window: i32,
    pub idle: callbacks::VoidFn,
    pub timers: Vec<Timer>,
    pub timer_seq: u64,
    /// Virtual milliseconds since glutInit: advances a fixed step per frame.
    pub clock_ms: u64,
    pub backend: Option<Box<dyn Backend>>,
    pub capture: capture::Capture,
    pub leave_main_loop: bool,
    pub action_on_close: i32,
    pub next_menu_id: i32,
    pub current_menu: i32,
}

impl Glut {
    const fn new() -> Self {
        Glut {
            initialized: false,
            program_name: String::new(),
            display_mode: 0,
            init_position: (-1, -1),
            init_size: DEFAULT_WINDOW_SIZE,
            windows: Vec::new(),
            current_window: 0,
            idle: None,
            timers: Vec::new(),
            timer_seq: 0,
            clock_ms: 0,
            backend: None,
            capture: capture::Capture::new(),
            leave_main_loop: false,
            action_on_close: names::GLUT_ACTION_EXIT,
            next_menu_id: 1,
            current_menu: 0,
        }
    }

    pub fn window(&mut self, id: i32) -> Option<&mut Window> {
        self.windows.iter_mut().find(|w| w.id == id)
    }

    pub fn current(&mut self) -> Option<&mut Window> {
        let id = self.current_window;
        self.window(id)
    }

    /// The window glint draws: the first one created.
    pub fn main_window(&mut self) -> Option<&mut Window> {
        self.windows.first_mut()
    }

    /// Makes window `id` the current window, and its context current on this thread.
    pub fn make_current(&mut self, id: i32) {
        let Some(window) = self.window(id) else { return };
        if let Some(Err(e)) = window.context.as_mut().map(|c| c.make_current()) {
            crate::gl::report_once(&format!("cannot make window {id}'s context current: {e}"));
        }
        self.current_window = id;
    }

    /// Runs `f` with the first window's context current (to present or capture its frame),
    /// then makes the current window's context current again.
    pub fn with_main_window_current<R>(&mut self, f: impl FnOnce(&mut Window) -> R) -> Option<R> {
        let current = self.current_window;
        let main = self.windows.first().map(|w| w.id)?;
        if main != current {
            self.make_current(main);
        }
        let result = self.windows.first_mut().map(f);
        if main != current {
            self.make_current(current);
        }
        result
    }

    pub fn double_buffered(&self) -> bool {
        self.display_mode & names::GLUT_DOUBLE != 0
    }
}

static GLUT: Mutex<Glut> = Mutex::new(Glut::new());

/// Locks GLUT's state. Never hold the guard while calling a user callback: callbacks call back
/// into GLUT.
pub fn glut() -> MutexGuard<'static, Glut> {
    GLUT.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}
