// GLUT windows, callbacks and the main loop in the fuzzer's calls (included by calls.rs).
//
// A fuzzer made for a run with windows (`Reach::Windows`) also creates, destroys, reshapes and
// switches headless GLUT windows and subwindows, registers callbacks of every kind, builds and
// attaches menus, queues the input a window system would report, and runs glutMainLoopEvent
// and glutMainLoop. The callbacks make random calls of their own, with a second fuzzer
// (`Reach::Callback`) that makes no window calls and compiles no lists, so that a callback never
// re-enters the loop or switches contexts behind the first one's back.
//
// What GLUT does to a process as freeglut would (exit when glutMainLoop has no window or ends
// with GLUT_ACTION_EXIT, a window larger than glint opens, a run that has presented the frames
// it was asked for) is kept out of reach: the run is headless with GLINT_FRAMES at its largest,
// glutMainLoop is entered only with a window and an idle callback that leaves it, with
// GLUT_ACTION_CONTINUE_EXECUTION, and window sizes stay small.

use glint::abi::dispatch::{bind, has_context, ContextHandle};
use glint::glut::enums::*;
use glint::glut::events::{make_window_current, queue, Event, InputEvent};
use std::cell::{Cell, RefCell};
use std::ffi::{c_char, c_int, c_uchar, c_uint};

/// What a fuzzer's calls may reach beyond its own context.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Reach {
    /// gl* calls and the GLUT calls that need no window, on the harness's context.
    Context,
    /// Those, and GLUT's windows, callbacks, menus, input and main loop.
    Windows,
    /// Calls made from inside GLUT's callbacks: no window, main-loop or list calls.
    Callback,
}

type Callback0 = unsafe extern "C" fn();
type Callback1 = unsafe extern "C" fn(c_int);
type Joystick = unsafe extern "C" fn(c_uint, c_int, c_int, c_int);

/// Windows (top-level and sub) a run keeps at once, at most: each has a framebuffer.
const MAX_WINDOWS: usize = 6;
/// Calls a callback makes, at most.
const CALLS_PER_CALLBACK: u64 = 12;

thread_local! {
    /// The fuzzer GLUT's callbacks make their calls with, during a run with windows.
    static CALLBACK_FUZZER: RefCell<Option<Fuzzer>> = const { RefCell::new(None) };
    /// Idle callbacks left before the one glutMainLoop was entered with leaves it.
    static IDLES_LEFT: Cell<u32> = const { Cell::new(0) };
}

/// GLUT set up once a process: headless whatever the environment, never ending the process for
/// want of frames, writing the frames of destroyed windows where they harm nothing.
fn start_glut() {
    static STARTED: std::sync::Once = std::sync::Once::new();
    STARTED.call_once(|| {
        let frames = option_env!("CARGO_TARGET_TMPDIR").map(std::path::PathBuf::from).unwrap_or_else(std::env::temp_dir).join("glint-fuzz-frames");
        std::fs::create_dir_all(&frames).expect("a directory for the windows' frames");
        std::env::set_var("GLINT_HEADLESS", "1");
        std::env::set_var("GLINT_BACKEND", "glint");
        std::env::set_var("GLINT_FRAMES", u32::MAX.to_string());
        std::env::set_var("GLINT_OUT", frames.join("window-%w.png"));
        for name in ["GLINT_INPUT", "GLINT_KEYS", "GLINT_EVERY", "GLINT_TIMING"] {
            std::env::remove_var(name);
        }
        let mut program = *b"fuzz\0";
        let mut argv = [program.as_mut_ptr() as *mut c_char, std::ptr::null_mut()];
        let mut argc = 1;
        unsafe {
            glutInit(&mut argc, argv.as_mut_ptr());
            glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION);
        }
    });
    glutInitWindowSize(WIDTH, HEIGHT);
}

/// Up to `at_most` random calls by the callbacks' fuzzer; none when a callback runs inside
/// another's calls.
fn calls_in_callback(at_most: u64) {
    CALLBACK_FUZZER.with(|slot| {
        let Ok(mut slot) = slot.try_borrow_mut() else { return };
        let Some(fz) = slot.as_mut() else { return };
        for _ in 0..fz.rng.below(at_most + 1) {
            fz.one_call();
        }
    });
}

/// A display callback: its calls, and mostly a glutSwapBuffers.
extern "C" fn on_display() {
    calls_in_callback(CALLS_PER_CALLBACK);
    let swap = CALLBACK_FUZZER.with(|slot| slot.try_borrow_mut().ok().and_then(|mut f| f.as_mut().map(|f| !f.rng.one_in(4))));
    if swap == Some(true) {
        glutSwapBuffers();
    }
}
extern "C" fn on_event() {
    calls_in_callback(CALLS_PER_CALLBACK);
}
extern "C" fn on_event_1(_: c_int) {
    calls_in_callback(CALLS_PER_CALLBACK);
}
extern "C" fn on_event_2(_: c_int, _: c_int) {
    calls_in_callback(CALLS_PER_CALLBACK);
}
extern "C" fn on_event_3(_: c_int, _: c_int, _: c_int) {
    calls_in_callback(CALLS_PER_CALLBACK);
}
extern "C" fn on_event_4(_: c_int, _: c_int, _: c_int, _: c_int) {
    calls_in_callback(CALLS_PER_CALLBACK);
}
extern "C" fn on_key(_: c_uchar, _: c_int, _: c_int) {
    calls_in_callback(CALLS_PER_CALLBACK);
}
extern "C" fn on_joystick(_: c_uint, _: c_int, _: c_int, _: c_int) {
    calls_in_callback(CALLS_PER_CALLBACK);
}
/// The idle callback glutMainLoop is entered with: it leaves the loop after a few calls.
extern "C" fn idle_then_leave() {
    calls_in_callback(CALLS_PER_CALLBACK);
    let left = IDLES_LEFT.get().saturating_sub(1);
    IDLES_LEFT.set(left);
    if left == 0 {
        glutLeaveMainLoop();
    }
}

/// GLUT's windows now, and whether each is top-level.
fn live_windows() -> Vec<(c_int, bool)> {
    glint::glut::glut().windows.iter().map(|w| (w.id, w.parent.is_none())).collect()
}

impl Fuzzer {
    /// Makes the harness's own context current; with `reach` Windows, sets GLUT up and the
    /// callbacks' fuzzer, seeded from this one's choices.
    fn start(&mut self, reach: Reach) {
        ARRAYS_POINTED.set(false);
        let home = ContextHandle::new(Context::new(WIDTH as usize, HEIGHT as usize));
        bind(Some(&home)).expect("the harness's context made current");
        self.home = Some(home);
        self.reach = reach;
        if reach == Reach::Windows {
            start_glut();
            let mut callbacks = Fuzzer::new(Rng::new(self.rng.next()), Arc::new(AtomicU64::new(0)));
            callbacks.reach = Reach::Callback;
            callbacks.trace = self.trace;
            CALLBACK_FUZZER.set(Some(callbacks));
        }
    }

    /// The harness's context current again (GLUT's current window none), for the checks.
    fn come_home(&self) {
        if self.reach == Reach::Windows {
            make_window_current(0);
        }
        if let Some(home) = &self.home {
            bind(Some(home)).expect("the harness's context made current again");
        }
    }

    /// Ends the run: every window, menu and timer goes (their contexts and callbacks hold the
    /// harness's buffers), then the harness's context.
    fn finish(&mut self) {
        if self.reach == Reach::Windows {
            self.come_home();
            for (id, top) in live_windows() {
                if top {
                    glutDestroyWindow(id);
                }
            }
            for &menu in &self.menus {
                glutDestroyMenu(menu);
            }
            self.menus.clear();
            {
                // What the next run must not inherit (a fresh process would not).
                let mut glut = glint::glut::glut();
                glut.timers.clear();
                glut.idle = None;
                glut.looping = glint::glut::mainloop::LoopState::new();
            }
            if let Some(callbacks) = CALLBACK_FUZZER.take() {
                self.callback_calls += callbacks.calls;
            }
        }
        let _ = bind(None);
        self.home = None;
    }

    /// A window's number: mostly one that exists, sometimes none.
    fn window_id(&mut self) -> c_int {
        let live = live_windows();
        match self.rng.below(8) {
            0 => self.int(),
            _ if live.is_empty() => 1,
            _ => live[self.rng.below(live.len() as u64) as usize].0,
        }
    }

    /// A window's width or height: small (GLUT ends a program asking for more than glint
    /// opens), sometimes zero or negative.
    fn window_extent(&mut self) -> c_int {
        self.rng.below(70) as c_int - 4
    }

    /// A menu's number: mostly one this run made.
    fn menu_id(&mut self) -> c_int {
        match (self.rng.below(6), self.menus.is_empty()) {
            (0, _) | (_, true) => self.int(),
            _ => self.menus[self.rng.below(self.menus.len() as u64) as usize],
        }
    }

    /// A label: random bytes, or NULL.
    fn label(&mut self) -> *const c_char {
        self.text() as *const c_char
    }

    fn window_call(&mut self) {
        // A context switch while a list is open would let lists grow into trees.
        let mut index = -1;
        unsafe { glGetIntegerv(GL_LIST_INDEX, &mut index) };
        if index != 0 {
            return self.glut_call();
        }
        match self.rng.below(12) {
            0 | 1 => self.window_lifetime_call(),
            2 => self.window_geometry_call(),
            3 | 4 => self.callback_call(),
            5 => self.menu_call(),
            6 | 7 => self.input_call(),
            8 => self.window_state_call(),
            _ => self.loop_call(),
        }
        if !has_context() {
            self.come_home();
        }
    }

    fn window_lifetime_call(&mut self) {
        let fz = self;
        let full = live_windows().len() >= MAX_WINDOWS;
        match fz.rng.below(6) {
            0 | 1 if !full => {
                call!(fz, glutInitWindowSize(w = fz.window_extent(), h = fz.window_extent()));
                call!(fz, glutInitWindowPosition(x = fz.int(), y = fz.int()));
                let mode = fz.rng.pick(&[GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH, GLUT_SINGLE, GLUT_DOUBLE | GLUT_ACCUM | GLUT_STENCIL]);
                call!(fz, glutInitDisplayMode(mode = if fz.rng.one_in(8) { fz.rng.next() as c_uint } else { mode }));
                call!(fz, glutCreateWindow(title = fz.label()));
            }
            2 if !full => {
                // Places near the parent: a negative one counts from its far edge, and one
                // far out would make a subwindow larger than glint opens (which ends the run).
                let (x, y) = (fz.rng.below(171) as c_int - 85, fz.rng.below(171) as c_int - 85);
                call!(fz, glutCreateSubWindow(parent = fz.window_id(), x = x, y = y, w = fz.window_extent(), h = fz.window_extent()));
            }
            3 => call!(fz, glutDestroyWindow(id = fz.window_id())),
            _ => call!(fz, glutSetWindow(id = fz.window_id())),
        }
    }

    fn window_geometry_call(&mut self) {
        let fz = self;
        match fz.rng.below(8) {
            0 | 1 => call!(fz, glutReshapeWindow(w = fz.window_extent(), h = fz.window_extent())),
            2 => call!(fz, glutPositionWindow(x = fz.int(), y = fz.int())),
            3 => call!(fz, glutShowWindow()),
            4 => call!(fz, glutHideWindow()),
            5 => call!(fz, glutPopWindow()),
            6 => call!(fz, glutPushWindow()),
            // Full screen is the virtual screen's 1920 x 1080: now and then.
            _ if fz.rng.one_in(4) => call!(fz, glutFullScreenToggle()),
            _ => call!(fz, glutLeaveFullScreen()),
        }
    }

    /// Registers one of the current window's callbacks (or GLUT's), or takes it away.
    fn callback_call(&mut self) {
        let fz = self;
        let none = fz.rng.one_in(5);
        // Not through call!, whose argument bindings would keep the functions' own types:
        // here the entry point's parameter makes each a callback pointer.
        macro_rules! set {
            ($f:ident, $cb:expr) => {{
                if fz.trace {
                    eprintln!(concat!(stringify!($f), "({})"), if none { "NULL" } else { stringify!($cb) });
                }
                fz.note(stringify!($f));
                $f(if none { None } else { Some($cb) })
            }};
        }
        match fz.rng.below(24) {
            0 | 1 => set!(glutDisplayFunc, on_display),
            2 => set!(glutReshapeFunc, on_event_2),
            3 => set!(glutKeyboardFunc, on_key),
            4 => set!(glutKeyboardUpFunc, on_key),
            5 => set!(glutSpecialFunc, on_event_3),
            6 => set!(glutSpecialUpFunc, on_event_3),
            7 => set!(glutMouseFunc, on_event_4),
            8 => set!(glutMotionFunc, on_event_2),
            9 => set!(glutPassiveMotionFunc, on_event_2),
            10 => set!(glutEntryFunc, on_event_1),
            11 => set!(glutVisibilityFunc, on_event_1),
            12 => set!(glutWindowStatusFunc, on_event_1),
            13 => set!(glutMouseWheelFunc, on_event_4),
            14 => set!(glutCloseFunc, on_event),
            15 => set!(glutWMCloseFunc, on_event),
            16 => set!(glutPositionFunc, on_event_2),
            17 => set!(glutMenuStatusFunc, on_event_3),
            18 => set!(glutMenuStateFunc, on_event_1),
            19 => set!(glutIdleFunc, on_event),
            20 => set!(glutOverlayDisplayFunc, on_event),
            21 => call!(fz, glutJoystickFunc(callback = Some(on_joystick as Joystick), poll = fz.int())),
            _ => {
                let ms = if fz.rng.one_in(4) { fz.rng.next() as c_uint } else { fz.rng.below(100) as c_uint };
                call!(fz, glutTimerFunc(ms = ms, callback = (!none).then_some(on_event_1 as Callback1), value = fz.int()))
            }
        }
    }

    fn menu_call(&mut self) {
        let fz = self;
        match fz.rng.below(10) {
            0 if fz.menus.len() < 8 => {
                let menu = call!(fz, glutCreateMenu(callback = (!fz.rng.one_in(8)).then_some(on_event_1 as Callback1)));
                fz.menus.push(menu);
            }
            1 => {
                let menu = fz.menu_id();
                fz.menus.retain(|&m| m != menu);
                call!(fz, glutDestroyMenu(menu = menu))
            }
            2 => call!(fz, glutSetMenu(menu = fz.menu_id())),
            3 | 4 => call!(fz, glutAddMenuEntry(label = fz.label(), value = fz.int())),
            5 => call!(fz, glutAddSubMenu(label = fz.label(), submenu = fz.menu_id())),
            6 => call!(fz, glutChangeToMenuEntry(item = fz.int(), label = fz.label(), value = fz.int())),
            7 => call!(fz, glutChangeToSubMenu(item = fz.int(), label = fz.label(), submenu = fz.menu_id())),
            8 => call!(fz, glutRemoveMenuItem(item = fz.int())),
            _ => {
                let button = fz.rng.below(4) as c_int - if fz.rng.one_in(6) { 9 } else { 0 };
                if fz.rng.one_in(3) {
                    call!(fz, glutDetachMenu(button = button))
                } else {
                    call!(fz, glutAttachMenu(button = button))
                }
            }
        }
    }

    /// Input as a window system reports it, queued for the loop's next iteration.
    fn input_call(&mut self) {
        let fz = self;
        let down = fz.rng.one_in(2);
        let event = match fz.rng.below(10) {
            0 | 1 => Event::Key { code: fz.rng.next() as u8, down, repeat: fz.rng.one_in(4) },
            2 => Event::Special { key: fz.int(), down, repeat: fz.rng.one_in(4) },
            3 | 4 => Event::Button { button: fz.rng.below(6) as c_int - 1, down },
            5 => Event::Wheel { direction: fz.int() },
            6 => Event::Motion,
            7 => Event::Entry { entered: down },
            8 => Event::Reshape { width: fz.window_extent(), height: fz.window_extent() },
            _ if fz.rng.one_in(3) => Event::Close,
            _ => Event::MenuChoice { button: fz.rng.below(3) as c_int, value: fz.int() },
        };
        let position = (!fz.rng.one_in(5)).then(|| (fz.int(), fz.int()));
        let modifiers = fz.rng.below(8) as c_int;
        fz.note("(window system input)");
        queue(InputEvent { window: fz.window_id(), position, modifiers, event });
        if fz.rng.one_in(4) {
            call!(fz, glutWarpPointer(x = fz.int(), y = fz.int()));
        }
    }

    fn window_state_call(&mut self) {
        let fz = self;
        match fz.rng.below(10) {
            0 => call!(fz, glutSetWindowTitle(title = fz.label())),
            1 => call!(fz, glutSetIconTitle(title = fz.label())),
            2 => call!(fz, glutSetCursor(cursor = fz.int())),
            3 => call!(fz, glutIgnoreKeyRepeat(ignore = fz.int())),
            4 => call!(fz, glutSetKeyRepeat(mode = fz.int())),
            5 => {
                call!(fz, glutGet(what = fz.rng.below(0x300) as GLenum));
                call!(fz, glutGetWindow());
                call!(fz, glutGetMenu());
            }
            6 => {
                call!(fz, glutLayerGet(what = fz.rng.below(0x300) as GLenum));
                call!(fz, glutDeviceGet(what = fz.rng.below(0x300) as GLenum));
            }
            7 => {
                let data = fz.inputs.as_mut_ptr().cast();
                call!(fz, glutSetWindowData(data = data));
                call!(fz, glutGetWindowData());
            }
            8 => call!(fz, glutPostWindowRedisplay(id = fz.window_id())),
            _ => call!(fz, glutSwapBuffers()),
        }
    }

    /// glutMainLoopEvent, or glutMainLoop with an idle callback that leaves it.
    fn loop_call(&mut self) {
        let fz = self;
        let live = live_windows();
        // A redisplay first: headless, a long run of iterations with nothing to do would end
        // the process, as a program's loop that can never see anything happen again.
        if let Some(&(id, _)) = live.first() {
            glutPostWindowRedisplay(id);
        }
        if live.iter().any(|&(_, top)| top) && fz.rng.one_in(4) {
            IDLES_LEFT.set(1 + fz.rng.below(6) as u32);
            call!(fz, glutIdleFunc(callback = Some(idle_then_leave as Callback0)));
            call!(fz, glutMainLoop());
        } else {
            call!(fz, glutMainLoopEvent());
        }
    }
}
