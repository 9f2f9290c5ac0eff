//! The window system's side: winit's connection, one window on the screen per top-level GLUT
//! window, each showing its [`Picture`] through softbuffer, and the events winit reports turned
//! into GLUT's ([`InputEvent`]).
//!
//! The event loop is pumped, never run: GLUT's main loop stays the program's, and winit only
//! collects what happened since the last pump, without calling anything of the program.

use super::super::events::{Event, InputEvent};
use super::keys::{self, GlutKey};
use super::menu::OpenMenu;
use super::picture::Picture;
use std::collections::HashMap;
use std::num::NonZeroU32;
use std::os::raw::c_int;
use std::rc::Rc;
use std::time::Duration;
use winit::application::ApplicationHandler;
use winit::dpi::{PhysicalPosition, PhysicalSize};
use winit::event::{DeviceEvent, DeviceId, ElementState, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, DeviceEvents, EventLoop};
use winit::keyboard::PhysicalKey;
use winit::platform::modifier_supplement::KeyEventExtModifierSupplement;
use winit::platform::pump_events::EventLoopExtPumpEvents;
use crate::glut::enums::GLUT_CURSOR_NONE;
use winit::window::{Fullscreen, Window, WindowId};

/// The connection to the display and the windows on it.
pub struct Screen {
    event_loop: EventLoop<()>,
    windows: Vec<Shown>,
    wheel_buttons: WheelButtons,
}

/// X11 wheel notches sent as buttons 4-7 (xdotool, VNC and other XTEST clients; evdev's wheel
/// emulation), whose release winit 0.30 reports as a second MouseWheel (fixed in winit 0.31,
/// rust-windowing/winit#4386). The raw device event of each release is counted, and the
/// wheel event that follows it dropped; a real wheel scrolls through valuators, whose button
/// events are flagged as emulated and reach neither count, so it is left alone.
#[derive(Default)]
struct WheelButtons {
    /// Releases seen and not yet matched, for X buttons 4, 5, 6 and 7.
    released: [u32; 4],
}

impl WheelButtons {
    fn device_event(&mut self, event: &DeviceEvent) {
        if let DeviceEvent::Button { button: button @ 4..=7, state: ElementState::Released } = *event {
            self.released[button as usize - 4] += 1;
        }
    }

    /// Whether `event` is the duplicate a button release gave.
    fn is_release_echo(&mut self, event: &WindowEvent) -> bool {
        let WindowEvent::MouseWheel { delta: MouseScrollDelta::LineDelta(x, y), .. } = *event else { return false };
        let button = match (x, y) {
            (0.0, 1.0) => 4,
            (0.0, -1.0) => 5,
            (1.0, 0.0) => 6,
            (-1.0, 0.0) => 7,
            _ => return false,
        };
        let pending = &mut self.released[button - 4];
        let echo = *pending > 0;
        *pending = pending.saturating_sub(1);
        echo
    }
}

/// A GLUT window on the screen.
pub struct Shown {
    pub glut_id: c_int,
    window: Rc<Window>,
    surface: softbuffer::Surface<Rc<Window>, Rc<Window>>,
    pub picture: Picture,
    /// The pop-up menu open over the window, drawn over its picture.
    pub menu: Option<OpenMenu>,
    pub pointer: Option<(c_int, c_int)>,
    modifiers: c_int,
    /// The GLUT key each held key gave when pressed: a release carries no text to tell.
    held: HashMap<PhysicalKey, GlutKey>,
}

impl Screen {
    /// Connects to the display the environment names (X11 or Wayland).
    pub fn connect() -> Result<Screen, String> {
        let mut builder = EventLoop::builder();
        // GLUT runs on whichever thread the program calls it from, not always the first.
        winit::platform::x11::EventLoopBuilderExtX11::with_any_thread(&mut builder, true);
        winit::platform::wayland::EventLoopBuilderExtWayland::with_any_thread(&mut builder, true);
        let event_loop = builder.build().map_err(|e| e.to_string())?;
        // Raw button events also when no window has the focus: the wheel goes to the window
        // under the pointer (see WheelButtons).
        event_loop.listen_device_events(DeviceEvents::Always);
        Ok(Screen { event_loop, windows: Vec::new(), wheel_buttons: WheelButtons::default() })
    }

    /// Opens a window on the screen for GLUT window `glut_id`; a negative coordinate of
    /// `position` leaves the place to the window system, as glutInitWindowPosition's default.
    pub fn open_window(&mut self, glut_id: c_int, title: &str, position: (c_int, c_int), size: (c_int, c_int)) -> Result<(), String> {
        let mut attributes = Window::default_attributes().with_title(title).with_inner_size(PhysicalSize::new(size.0.max(1) as u32, size.1.max(1) as u32));
        if position.0 >= 0 && position.1 >= 0 {
            attributes = attributes.with_position(PhysicalPosition::new(position.0, position.1));
        }
        // Windows are made between pumps, outside any handler, so through the loop itself.
        #[allow(deprecated)]
        let window = Rc::new(self.event_loop.create_window(attributes).map_err(|e| e.to_string())?);
        let context = softbuffer::Context::new(window.clone()).map_err(|e| e.to_string())?;
        let surface = softbuffer::Surface::new(&context, window.clone()).map_err(|e| e.to_string())?;
        let picture = Picture::default();
        self.windows.push(Shown { glut_id, window, surface, picture, menu: None, pointer: None, modifiers: 0, held: HashMap::new() });
        Ok(())
    }

    pub fn window(&mut self, glut_id: c_int) -> Option<&mut Shown> {
        self.windows.iter_mut().find(|w| w.glut_id == glut_id)
    }

    pub fn windows(&self) -> impl Iterator<Item = &Shown> {
        self.windows.iter()
    }

    pub fn close_window(&mut self, glut_id: c_int) {
        self.windows.retain(|w| w.glut_id != glut_id);
    }

    /// Collects what happened since the last pump, waiting up to `timeout` for something to
    /// happen (None: until something does). Windows are redrawn from their pictures when the
    /// window system asks, without a GLUT event.
    pub fn pump(&mut self, timeout: Option<Duration>) -> Vec<InputEvent> {
        let mut collector = Collector { windows: &mut self.windows, wheel_buttons: &mut self.wheel_buttons, inputs: Vec::new() };
        let _ = self.event_loop.pump_app_events(timeout, &mut collector);
        collector.inputs
    }
}

impl Shown {
    /// Shows the picture, with the open menu over it, in the window as large as it is now.
    pub fn redraw(&mut self) -> Result<(), String> {
        let size = self.window.inner_size();
        let (Some(width), Some(height)) = (NonZeroU32::new(size.width), NonZeroU32::new(size.height)) else { return Ok(()) };
        self.surface.resize(width, height).map_err(|e| e.to_string())?;
        let mut buffer = self.surface.buffer_mut().map_err(|e| e.to_string())?;
        self.picture.copy_into(&mut buffer, width.get() as usize);
        if let Some(menu) = &self.menu {
            menu.draw(&mut buffer, width.get() as usize);
        }
        buffer.present().map_err(|e| e.to_string())
    }

    pub fn set_title(&self, title: &str) {
        self.window.set_title(title);
    }

    /// Asks the window system for a new inner size; the window's Reshape follows when it agrees.
    pub fn request_size(&self, size: (c_int, c_int)) {
        let _ = self.window.request_inner_size(PhysicalSize::new(size.0.max(1) as u32, size.1.max(1) as u32));
    }

    pub fn set_position(&self, position: (c_int, c_int)) {
        self.window.set_outer_position(PhysicalPosition::new(position.0, position.1));
    }

    /// The size of the monitor the window is on (the first monitor's when the window system
    /// does not say).
    pub fn monitor_size(&self) -> Option<(c_int, c_int)> {
        let monitor = self.window.current_monitor().or_else(|| self.window.primary_monitor())?;
        let size = monitor.size();
        Some((size.width as c_int, size.height as c_int))
    }

    /// glutFullScreen and its way back: the window manager is asked (EWMH on X11, xdg-shell on
    /// Wayland), and the window is also given the `size` at `position` GLUT chose, which is
    /// all a display without a window manager does, as freeglut does there.
    pub fn set_full_screen(&self, on: bool, size: (c_int, c_int), position: (c_int, c_int)) {
        self.window.set_fullscreen(on.then(|| Fullscreen::Borderless(self.window.current_monitor())));
        self.request_size(size);
        self.set_position(position);
    }

    /// glutSetCursor: GLUT's shapes as the nearest the window system's cursor theme has.
    pub fn set_cursor(&self, cursor: c_int) {
        self.window.set_cursor_visible(cursor != GLUT_CURSOR_NONE);
        self.window.set_cursor(keys::cursor_icon(cursor));
    }

    /// glutWarpPointer, at `at` in the window's pixels; the window system reports the motion.
    pub fn warp_pointer(&self, at: (c_int, c_int)) -> Result<(), String> {
        self.window.set_cursor_position(PhysicalPosition::new(at.0, at.1)).map_err(|e| e.to_string())
    }

    pub fn size(&self) -> (c_int, c_int) {
        let size = self.window.inner_size();
        (size.width as c_int, size.height as c_int)
    }

    /// The GLUT events of one winit event (a sideways wheel notch is a press and a release).
    fn translate(&mut self, event: WindowEvent, out: &mut Vec<Event>) {
        match event {
            WindowEvent::Resized(size) => out.push(Event::Reshape { width: size.width as c_int, height: size.height as c_int }),
            WindowEvent::CloseRequested => out.push(Event::Close),
            WindowEvent::ModifiersChanged(modifiers) => self.modifiers = keys::glut_modifiers(modifiers.state()),
            WindowEvent::CursorMoved { position, .. } => {
                self.pointer = Some((position.x.floor() as c_int, position.y.floor() as c_int));
                out.push(Event::Motion);
            }
            WindowEvent::CursorEntered { .. } => out.push(Event::Entry { entered: true }),
            WindowEvent::CursorLeft { .. } => out.push(Event::Entry { entered: false }),
            WindowEvent::MouseInput { state, button, .. } => out.push(Event::Button { button: keys::glut_button(button), down: state == ElementState::Pressed }),
            WindowEvent::MouseWheel { delta, .. } => {
                let (dx, dy) = match delta {
                    MouseScrollDelta::LineDelta(x, y) => (x as f64, y as f64),
                    MouseScrollDelta::PixelDelta(p) => (p.x, p.y),
                };
                match keys::wheel_button(dx, dy) {
                    Some(3) => out.push(Event::Wheel { direction: 1 }),
                    Some(4) => out.push(Event::Wheel { direction: -1 }),
                    Some(button) => out.extend([true, false].map(|down| Event::Button { button, down })),
                    None => {}
                }
            }
            WindowEvent::KeyboardInput { event, .. } => {
                let down = event.state == ElementState::Pressed;
                let key = if down {
                    let key = keys::glut_key(event.text_with_all_modifiers(), &event.logical_key, event.location);
                    if let Some(key) = key {
                        self.held.insert(event.physical_key, key);
                    }
                    key
                } else {
                    self.held.remove(&event.physical_key).or_else(|| keys::glut_key(None, &event.logical_key, event.location))
                };
                let repeat = event.repeat;
                match key {
                    Some(GlutKey::Ascii(code)) => out.push(Event::Key { code, down, repeat }),
                    Some(GlutKey::Special(key)) => out.push(Event::Special { key, down, repeat }),
                    None => {}
                }
            }
            _ => {}
        }
    }
}

/// Gathers one pump's events.
struct Collector<'a> {
    windows: &'a mut Vec<Shown>,
    wheel_buttons: &'a mut WheelButtons,
    inputs: Vec<InputEvent>,
}

impl ApplicationHandler for Collector<'_> {
    fn resumed(&mut self, _: &ActiveEventLoop) {}

    fn window_event(&mut self, _: &ActiveEventLoop, id: WindowId, event: WindowEvent) {
        let Some(shown) = self.windows.iter_mut().find(|w| w.window.id() == id) else { return };
        if matches!(event, WindowEvent::RedrawRequested) {
            if let Err(e) = shown.redraw() {
                crate::gl::report_once(&format!("cannot draw window {}: {e}", shown.glut_id));
            }
            return;
        }
        if self.wheel_buttons.is_release_echo(&event) {
            return;
        }
        let mut events = Vec::new();
        shown.translate(event, &mut events);
        // The pointer is in the top-level window's pixels (None before it was seen there).
        let (window, position, modifiers) = (shown.glut_id, shown.pointer, shown.modifiers);
        self.inputs.extend(events.into_iter().map(|event| InputEvent { window, position, modifiers, event }));
    }

    fn device_event(&mut self, _: &ActiveEventLoop, _: DeviceId, event: DeviceEvent) {
        self.wheel_buttons.device_event(&event);
    }
}
