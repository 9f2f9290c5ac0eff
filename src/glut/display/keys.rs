//! The display's keys, buttons and modifiers as GLUT names them, with freeglut's conventions on
//! X11: a key that gives text is an ASCII key (its first byte, Ctrl applied: Ctrl+A is 1),
//! any other is a special key (GLUT_KEY_*), or nothing GLUT names; X11's buttons counted from
//! 0, the wheel as buttons 3 (up) and 4 (down), a sideways wheel as 5 (left) and 6 (right).
//! And GLUT's cursor shapes as the window system's cursor theme names them.

use super::super::enums::*;
use std::os::raw::c_int;
use winit::event::MouseButton;
use winit::keyboard::{Key, KeyLocation, ModifiersState, NamedKey};
use winit::window::CursorIcon;

/// A key as a GLUT callback receives it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GlutKey {
    /// For glutKeyboardFunc and glutKeyboardUpFunc.
    Ascii(u8),
    /// A GLUT_KEY_* code, for glutSpecialFunc and glutSpecialUpFunc.
    Special(c_int),
}

/// The key of a press: its text when it has one that fits a byte (as XLookupString gives
/// freeglut), else its special code.
pub fn glut_key(text: Option<&str>, key: &Key, location: KeyLocation) -> Option<GlutKey> {
    let first = text.and_then(|t| t.chars().next());
    match first {
        Some(c) if (c as u32) <= 0xFF => Some(GlutKey::Ascii(c as u32 as u8)),
        _ => match key {
            Key::Named(named) => special(*named, location).map(GlutKey::Special),
            _ => None,
        },
    }
}

/// freeglut's special keys (keypad keys without Num Lock are the same as the others).
fn special(key: NamedKey, location: KeyLocation) -> Option<c_int> {
    let right = location == KeyLocation::Right;
    let side = |left: c_int, right_code: c_int| if right { right_code } else { left };
    Some(match key {
        NamedKey::F1 => GLUT_KEY_F1,
        NamedKey::F2 => GLUT_KEY_F2,
        NamedKey::F3 => GLUT_KEY_F3,
        NamedKey::F4 => GLUT_KEY_F4,
        NamedKey::F5 => GLUT_KEY_F5,
        NamedKey::F6 => GLUT_KEY_F6,
        NamedKey::F7 => GLUT_KEY_F7,
        NamedKey::F8 => GLUT_KEY_F8,
        NamedKey::F9 => GLUT_KEY_F9,
        NamedKey::F10 => GLUT_KEY_F10,
        NamedKey::F11 => GLUT_KEY_F11,
        NamedKey::F12 => GLUT_KEY_F12,
        NamedKey::ArrowLeft => GLUT_KEY_LEFT,
        NamedKey::ArrowUp => GLUT_KEY_UP,
        NamedKey::ArrowRight => GLUT_KEY_RIGHT,
        NamedKey::ArrowDown => GLUT_KEY_DOWN,
        NamedKey::PageUp => GLUT_KEY_PAGE_UP,
        NamedKey::PageDown => GLUT_KEY_PAGE_DOWN,
        NamedKey::Home => GLUT_KEY_HOME,
        NamedKey::End => GLUT_KEY_END,
        NamedKey::Insert => GLUT_KEY_INSERT,
        NamedKey::NumLock => GLUT_KEY_NUM_LOCK,
        NamedKey::Clear => GLUT_KEY_BEGIN,
        // The Delete key gives text (127); only the keypad's, without Num Lock, does not.
        NamedKey::Delete => GLUT_KEY_DELETE,
        NamedKey::Shift => side(GLUT_KEY_SHIFT_L, GLUT_KEY_SHIFT_R),
        NamedKey::Control => side(GLUT_KEY_CTRL_L, GLUT_KEY_CTRL_R),
        NamedKey::Alt => side(GLUT_KEY_ALT_L, GLUT_KEY_ALT_R),
        NamedKey::Super | NamedKey::Meta => side(GLUT_KEY_SUPER_L, GLUT_KEY_SUPER_R),
        _ => return None,
    })
}

/// glutGetModifiers' bits.
pub fn glut_modifiers(state: ModifiersState) -> c_int {
    let bit = |on: bool, value: c_int| if on { value } else { 0 };
    bit(state.shift_key(), GLUT_ACTIVE_SHIFT) | bit(state.control_key(), GLUT_ACTIVE_CTRL) | bit(state.alt_key(), GLUT_ACTIVE_ALT) | bit(state.super_key(), GLUT_ACTIVE_SUPER)
}

/// GLUT's number for a mouse button: X11's, counted from 0 (back and forward are X buttons 8
/// and 9).
pub fn glut_button(button: MouseButton) -> c_int {
    match button {
        MouseButton::Left => GLUT_LEFT_BUTTON,
        MouseButton::Middle => GLUT_MIDDLE_BUTTON,
        MouseButton::Right => GLUT_RIGHT_BUTTON,
        MouseButton::Back => 7,
        MouseButton::Forward => 8,
        MouseButton::Other(n) => (n as c_int - 1).max(0),
    }
}

/// The wheel buttons one step of a wheel gives: up, down, left, right as X11 numbers them.
pub fn wheel_button(dx: f64, dy: f64) -> Option<c_int> {
    if dy > 0.0 {
        Some(3)
    } else if dy < 0.0 {
        Some(4)
    } else if dx < 0.0 {
        Some(5)
    } else if dx > 0.0 {
        Some(6)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_ascii_with_control_applied() {
        let a = Key::Character("a".into());
        assert_eq!(glut_key(Some("a"), &a, KeyLocation::Standard), Some(GlutKey::Ascii(b'a')));
        assert_eq!(glut_key(Some("\u{1}"), &a, KeyLocation::Standard), Some(GlutKey::Ascii(1)));
        let escape = Key::Named(NamedKey::Escape);
        assert_eq!(glut_key(Some("\u{1b}"), &escape, KeyLocation::Standard), Some(GlutKey::Ascii(27)));
        assert_eq!(glut_key(Some("é"), &Key::Character("é".into()), KeyLocation::Standard), Some(GlutKey::Ascii(0xE9)));
        assert_eq!(glut_key(Some("€"), &Key::Character("€".into()), KeyLocation::Standard), None);
    }

    #[test]
    fn keys_without_text_are_special() {
        let named = |k| Key::Named(k);
        assert_eq!(glut_key(None, &named(NamedKey::ArrowLeft), KeyLocation::Numpad), Some(GlutKey::Special(GLUT_KEY_LEFT)));
        assert_eq!(glut_key(None, &named(NamedKey::F12), KeyLocation::Standard), Some(GlutKey::Special(GLUT_KEY_F12)));
        assert_eq!(glut_key(None, &named(NamedKey::Shift), KeyLocation::Right), Some(GlutKey::Special(GLUT_KEY_SHIFT_R)));
        assert_eq!(glut_key(None, &named(NamedKey::Control), KeyLocation::Left), Some(GlutKey::Special(GLUT_KEY_CTRL_L)));
        assert_eq!(glut_key(None, &named(NamedKey::CapsLock), KeyLocation::Standard), None);
    }

    #[test]
    fn buttons_and_wheel_as_x11_numbers_them() {
        assert_eq!(glut_button(MouseButton::Right), GLUT_RIGHT_BUTTON);
        assert_eq!(glut_button(MouseButton::Other(10)), 9);
        assert_eq!(wheel_button(0.0, 1.0), Some(3));
        assert_eq!(wheel_button(0.0, -2.0), Some(4));
        assert_eq!(wheel_button(-1.0, 0.0), Some(5));
        assert_eq!(wheel_button(0.0, 0.0), None);
    }

    #[test]
    fn modifiers_as_glut_bits() {
        assert_eq!(glut_modifiers(ModifiersState::SHIFT | ModifiersState::ALT), GLUT_ACTIVE_SHIFT | GLUT_ACTIVE_ALT);
        assert_eq!(glut_modifiers(ModifiersState::empty()), 0);
    }
}

/// The theme's cursor nearest to GLUT cursor `cursor` (the shapes freeglut takes from X11's
/// cursor font); the default arrow for GLUT_CURSOR_INHERIT, GLUT_CURSOR_NONE (hidden by the
/// caller) and unknown values.
pub fn cursor_icon(cursor: c_int) -> CursorIcon {
    match cursor {
        GLUT_CURSOR_INFO => CursorIcon::Pointer,
        GLUT_CURSOR_DESTROY => CursorIcon::NotAllowed,
        GLUT_CURSOR_HELP => CursorIcon::Help,
        GLUT_CURSOR_CYCLE => CursorIcon::Move,
        GLUT_CURSOR_SPRAY => CursorIcon::Cell,
        GLUT_CURSOR_WAIT => CursorIcon::Wait,
        GLUT_CURSOR_TEXT => CursorIcon::Text,
        GLUT_CURSOR_CROSSHAIR | GLUT_CURSOR_FULL_CROSSHAIR => CursorIcon::Crosshair,
        GLUT_CURSOR_UP_DOWN => CursorIcon::NsResize,
        GLUT_CURSOR_LEFT_RIGHT => CursorIcon::EwResize,
        GLUT_CURSOR_TOP_SIDE => CursorIcon::NResize,
        GLUT_CURSOR_BOTTOM_SIDE => CursorIcon::SResize,
        GLUT_CURSOR_LEFT_SIDE => CursorIcon::WResize,
        GLUT_CURSOR_RIGHT_SIDE => CursorIcon::EResize,
        GLUT_CURSOR_TOP_LEFT_CORNER => CursorIcon::NwResize,
        GLUT_CURSOR_TOP_RIGHT_CORNER => CursorIcon::NeResize,
        GLUT_CURSOR_BOTTOM_RIGHT_CORNER => CursorIcon::SeResize,
        GLUT_CURSOR_BOTTOM_LEFT_CORNER => CursorIcon::SwResize,
        _ => CursorIcon::Default,
    }
}
