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
