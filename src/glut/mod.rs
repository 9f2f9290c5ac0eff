//! GLUT over glint's windows: a window is a GL context of the window's size. Headless (no
//! window system), glutMainLoop runs on a virtual clock, input comes from a script
//! ([`script`], delivered through [`events::deliver`], which a window system can feed as
//! well), and the frames are written to image files ([`mainloop`]), or shown by a
//! [`capture::FrameSink`].

pub mod api;
pub mod args;
pub mod backend;
pub mod callbacks;
pub mod desktop;
pub mod capture;
pub mod display;
pub mod enums;
pub mod font_handles;
pub mod fonts;
pub mod fonts_glyphs;
pub mod gl_api;
pub mod events;
pub mod mainloop;
pub mod menus;
pub mod script;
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

/// One window, with a GL context of its own: a top-level window, or a subwindow drawn inside
/// its parent.
pub struct Window {
    pub id: i32,
    /// The window a subwindow lies in; None for a top-level window.
    pub parent: Option<i32>,
    /// None only when its context could not be made (the reason was said).
    pub context: Option<Box<dyn WindowContext>>,
    pub title: String,
    /// A top-level window's place on the screen; a subwindow's in its parent (top-left origin).
    pub position: (i32, i32),
    pub size: (i32, i32),
    pub callbacks: Callbacks,
    pub needs_redisplay: bool,
    /// glutReshapeWindow was called: the reshape callback runs before the next display.
    pub reshape_pending: bool,
    /// The menu attached to each mouse button (0: none).
    pub menus: [i32; menus::MENU_BUTTONS],
    /// glutIgnoreKeyRepeat.
    pub ignore_key_repeat: bool,
    /// glutSetWindowData / glutGetWindowData.
    pub data: usize,
    /// glutSetCursor: remembered for glutGet(GLUT_WINDOW_CURSOR).
    pub cursor: i32,
    /// In full screen (glutFullScreen): the size and position to go back to.
    pub full_screen: Option<((i32, i32), (i32, i32))>,
    /// False after glutHideWindow or glutIconifyWindow: not drawn, and no pointer events.
    pub shown: bool,
    /// The reshape and visibility callbacks have run once (the window is on the screen).
    pub mapped: bool,
    /// GLUT_DOUBLE was in the display mode when the window was created.
    pub double_buffered: bool,
    /// A single-buffered window whose context presents at each glFlush and glFinish (glint's):
    /// what it shows is what the program flushed.
    pub presents_at_flush: bool,
    /// The context's flush count when GLUT last took a flushed frame of it.
    pub flushes_presented: u32,
    /// What the window shows: its last presented frame, read back (a reference GL's) or held
    /// by glint's context.
    pub presented: capture::Presented,
}

impl Window {
    /// A window of `size` at `position`, with no callbacks yet.
    pub fn new(id: i32, parent: Option<i32>, context: Option<Box<dyn WindowContext>>, position: (i32, i32), size: (i32, i32)) -> Window {
        Window {
            id,
            parent,
            context,
            title: String::new(),
            position,
            size,
            callbacks: Callbacks::default(),
            needs_redisplay: true,
            reshape_pending: true,
            menus: [0; menus::MENU_BUTTONS],
            ignore_key_repeat: false,
            data: 0,
            cursor: 0,
            full_screen: None,
            shown: true,
            mapped: false,
            double_buffered: false,
            presents_at_flush: false,
            flushes_presented: 0,
            presented: capture::Presented::Nothing,
        }
    }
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
    pub menus: menus::Menus,
    pub input: events::InputState,
    /// The input script of a headless run (GLINT_INPUT, GLINT_KEYS).
    pub script: Option<script::Script>,
    /// Where a window system shows the frames (none headless).
    pub sink: Option<Box<dyn capture::FrameSink>>,
    pub looping: mainloop::LoopState,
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
            menus: menus::Menus::new(),
            input: events::InputState::new(),
            script: None,
            sink: None,
            looping: mainloop::LoopState::new(),
        }
    }

    pub fn window(&mut self, id: i32) -> Option<&mut Window> {
        self.windows.iter_mut().find(|w| w.id == id)
    }

    pub fn window_ref(&self, id: i32) -> Option<&Window> {
        self.windows.iter().find(|w| w.id == id)
    }

    /// The subwindows of `id`, bottom first (the last created or raised lies on top).
    pub fn children(&self, id: i32) -> Vec<i32> {
        self.windows.iter().filter(|w| w.parent == Some(id)).map(|w| w.id).collect()
    }

    /// The top-level window that `id` lies in (itself for a top-level window).
    pub fn top_level_of(&self, id: i32) -> Option<i32> {
        let mut window = self.window_ref(id)?;
        while let Some(parent) = window.parent {
            window = self.window_ref(parent)?;
        }
        Some(window.id)
    }

    pub fn current(&mut self) -> Option<&mut Window> {
        let id = self.current_window;
        self.window(id)
    }

    /// Makes window `id` the current window, and its context current on this thread.
    pub fn make_current(&mut self, id: i32) {
        let Some(window) = self.window(id) else { return };
        if let Some(Err(e)) = window.context.as_mut().map(|c| c.make_current()) {
            crate::gl::report_once(&format!("cannot make window {id}'s context current: {e}"));
        }
        self.current_window = id;
    }
}

static GLUT: Mutex<Glut> = Mutex::new(Glut::new());

/// Locks GLUT's state. Never hold the guard while calling a user callback: callbacks call back
/// into GLUT.
pub fn glut() -> MutexGuard<'static, Glut> {
    GLUT.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}
