//! The callbacks a program registers, as C function pointers (None when unset or reset to NULL).

use std::os::raw::{c_int, c_uchar};

pub type VoidFn = Option<unsafe extern "C" fn()>;
pub type SizeFn = Option<unsafe extern "C" fn(c_int, c_int)>;
pub type IntFn = Option<unsafe extern "C" fn(c_int)>;
pub type KeyFn = Option<unsafe extern "C" fn(c_uchar, c_int, c_int)>;
pub type SpecialFn = Option<unsafe extern "C" fn(c_int, c_int, c_int)>;
pub type MouseFn = Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int)>;
pub type TripleFn = Option<unsafe extern "C" fn(c_int, c_int, c_int)>;

/// A window's callbacks.
#[derive(Clone, Copy, Default)]
pub struct Callbacks {
    pub display: VoidFn,
    pub reshape: SizeFn,
    pub visibility: IntFn,
    pub window_status: IntFn,
    pub entry: IntFn,
    pub keyboard: KeyFn,
    pub keyboard_up: KeyFn,
    pub special: SpecialFn,
    pub special_up: SpecialFn,
    pub mouse: MouseFn,
    pub motion: SizeFn,
    pub passive_motion: SizeFn,
    pub mouse_wheel: MouseFn,
    pub close: VoidFn,
    pub position: SizeFn,
    pub spaceball_motion: TripleFn,
    pub spaceball_rotate: TripleFn,
    pub spaceball_button: SizeFn,
    pub button_box: SizeFn,
    pub dials: SizeFn,
    pub tablet_motion: SizeFn,
    pub tablet_button: MouseFn,
    pub joystick: Option<unsafe extern "C" fn(std::os::raw::c_uint, c_int, c_int, c_int)>,
}

/// A pending glutTimerFunc.
#[derive(Clone, Copy)]
pub struct Timer {
    /// Virtual time in milliseconds at which it fires.
    pub due_ms: u64,
    /// Registration order, so timers due at the same time fire in the order they were set.
    pub seq: u64,
    pub func: IntFn,
    pub value: c_int,
}
