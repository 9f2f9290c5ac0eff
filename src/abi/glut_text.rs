//! Exported GLUT text calls (freeglut_std.h / freeglut_ext.h signatures): bitmap characters
//! through glBitmap, stroke characters as GL_LINES, and their metrics. The fonts are glint's own
//! (see `crate::glut::fonts`); a pointer that is not one of the font handles draws nothing and
//! measures 0, with a note on stderr.

use crate::gl::report_once;
use crate::gl::enums::*;
use crate::abi::glut_fonts::font_from_handle;
use crate::gl::types::*;
use crate::glut::fonts::{bitmap_font, stroke_font, BitmapFont, BitmapGlyph, StrokeFont};
use crate::glut::gl_api::{gl, GlApi};
use std::ffi::{c_int, c_uchar, c_void};

fn bitmap_font_of(handle: *mut c_void, call: &str) -> Option<&'static BitmapFont> {
    let font = font_from_handle(handle).and_then(bitmap_font);
    if font.is_none() {
        report_once(&format!("{call}: not a GLUT bitmap font handle"));
    }
    font
}

fn stroke_font_of(handle: *mut c_void, call: &str) -> Option<&'static StrokeFont> {
    let font = font_from_handle(handle).and_then(stroke_font);
    if font.is_none() {
        report_once(&format!("{call}: not a GLUT stroke font handle"));
    }
    font
}

fn gl_or_report(call: &str) -> Option<&'static GlApi> {
    gl().map_err(|message| report_once(&format!("{call} cannot draw: {message}"))).ok()
}

/// The bytes of a C string, none for a null pointer.
unsafe fn c_string<'a>(s: *const c_uchar) -> &'a [u8] {
    if s.is_null() {
        &[]
    } else {
        std::ffi::CStr::from_ptr(s as *const std::ffi::c_char).to_bytes()
    }
}

/// The unpack modes glBitmap needs for glint's glyph rows, set for the duration of `draw` and
/// then put back as the program had them (as freeglut does).
unsafe fn with_glyph_unpack_state(api: &GlApi, draw: impl FnOnce()) {
    const MODES: [(GLenum, GLint); 6] = [
        (GL_UNPACK_SWAP_BYTES, 0),
        (GL_UNPACK_LSB_FIRST, 0),
        (GL_UNPACK_ROW_LENGTH, 0),
        (GL_UNPACK_SKIP_ROWS, 0),
        (GL_UNPACK_SKIP_PIXELS, 0),
        (GL_UNPACK_ALIGNMENT, 1),
    ];
    let mut saved = [0 as GLint; 6];
    for (slot, (mode, value)) in saved.iter_mut().zip(MODES) {
        (api.get_integerv)(mode, slot);
        (api.pixel_storei)(mode, value);
    }
    draw();
    for (value, (mode, _)) in saved.into_iter().zip(MODES) {
        (api.pixel_storei)(mode, value);
    }
}

unsafe fn draw_bitmap_glyph(api: &GlApi, glyph: &BitmapGlyph) {
    let bits = if glyph.bits.is_empty() { std::ptr::null() } else { glyph.bits.as_ptr() };
    (api.bitmap)(glyph.width, glyph.height, glyph.x_origin, glyph.y_origin, glyph.advance, 0.0, bits);
}

#[no_mangle]
pub extern "C" fn glutBitmapCharacter(font: *mut c_void, character: c_int) {
    let Some(font) = bitmap_font_of(font, "glutBitmapCharacter") else { return };
    let (Some(glyph), Some(api)) = (font.glyph(character), gl_or_report("glutBitmapCharacter")) else { return };
    // SAFETY: GL calls with valid enums; the glyph's rows match its size at alignment 1.
    unsafe { with_glyph_unpack_state(api, || draw_bitmap_glyph(api, glyph)) }
}

/// glutBitmapString: the characters in a row; a newline goes back to where the string started
/// and down one line.
#[no_mangle]
pub unsafe extern "C" fn glutBitmapString(font: *mut c_void, string: *const c_uchar) {
    let Some(font) = bitmap_font_of(font, "glutBitmapString") else { return };
    let Some(api) = gl_or_report("glutBitmapString") else { return };
    let text = c_string(string);
    with_glyph_unpack_state(api, || {
        let mut line_x = 0.0;
        for &c in text {
            if c == b'\n' {
                (api.bitmap)(0, 0, 0.0, 0.0, -line_x, -(font.line_height as f32), std::ptr::null());
                line_x = 0.0;
            } else if let Some(glyph) = font.glyph(c as i32) {
                draw_bitmap_glyph(api, glyph);
                line_x += glyph.advance;
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glutBitmapWidth(font: *mut c_void, character: c_int) -> c_int {
    bitmap_font_of(font, "glutBitmapWidth").and_then(|f| f.glyph(character)).map_or(0, |g| g.advance as c_int)
}

/// The width of the widest line of `string`.
#[no_mangle]
pub unsafe extern "C" fn glutBitmapLength(font: *mut c_void, string: *const c_uchar) -> c_int {
    let Some(font) = bitmap_font_of(font, "glutBitmapLength") else { return 0 };
    widest_line(c_string(string), |c| font.glyph(c as i32).map_or(0.0, |g| g.advance)) as c_int
}

#[no_mangle]
pub extern "C" fn glutBitmapHeight(font: *mut c_void) -> c_int {
    bitmap_font_of(font, "glutBitmapHeight").map_or(0, |f| f.line_height)
}

/// The widest line of `text` with each character `advance` wide.
fn widest_line(text: &[u8], advance: impl Fn(u8) -> f32) -> f32 {
    text.split(|&c| c == b'\n').map(|line| line.iter().map(|&c| advance(c)).sum::<f32>()).fold(0.0, f32::max)
}

/// Draws one stroke character at the origin and moves the modelview origin past it.
unsafe fn draw_stroke_character(api: &GlApi, font: &StrokeFont, character: c_int) -> f32 {
    let Some(glyph) = font.glyph(character) else { return 0.0 };
    if !glyph.segments.is_empty() {
        (api.begin)(GL_LINES);
        for [a, b] in &glyph.segments {
            (api.vertex2f)(a[0], a[1]);
            (api.vertex2f)(b[0], b[1]);
        }
        (api.end)();
    }
    (api.translatef)(glyph.advance, 0.0, 0.0);
    glyph.advance
}

#[no_mangle]
pub extern "C" fn glutStrokeCharacter(font: *mut c_void, character: c_int) {
    let Some(font) = stroke_font_of(font, "glutStrokeCharacter") else { return };
    let Some(api) = gl_or_report("glutStrokeCharacter") else { return };
    // SAFETY: GL calls with valid enums.
    unsafe { draw_stroke_character(api, font, character) };
}

/// glutStrokeString: a newline moves back to where the line started and down by the height.
#[no_mangle]
pub unsafe extern "C" fn glutStrokeString(font: *mut c_void, string: *const c_uchar) {
    let Some(font) = stroke_font_of(font, "glutStrokeString") else { return };
    let Some(api) = gl_or_report("glutStrokeString") else { return };
    let mut line_x = 0.0;
    for &c in c_string(string) {
        if c == b'\n' {
            (api.translatef)(-line_x, -font.height, 0.0);
            line_x = 0.0;
        } else {
            line_x += draw_stroke_character(api, font, c as c_int);
        }
    }
}

#[no_mangle]
pub extern "C" fn glutStrokeWidthf(font: *mut c_void, character: c_int) -> GLfloat {
    stroke_font_of(font, "glutStrokeWidth").and_then(|f| f.glyph(character)).map_or(0.0, |g| g.advance)
}

#[no_mangle]
pub extern "C" fn glutStrokeWidth(font: *mut c_void, character: c_int) -> c_int {
    glutStrokeWidthf(font, character) as c_int
}

#[no_mangle]
pub unsafe extern "C" fn glutStrokeLengthf(font: *mut c_void, string: *const c_uchar) -> GLfloat {
    let Some(font) = stroke_font_of(font, "glutStrokeLength") else { return 0.0 };
    widest_line(c_string(string), |c| font.glyph(c as i32).map_or(0.0, |g| g.advance))
}

#[no_mangle]
pub unsafe extern "C" fn glutStrokeLength(font: *mut c_void, string: *const c_uchar) -> c_int {
    glutStrokeLengthf(font, string) as c_int
}

#[no_mangle]
pub extern "C" fn glutStrokeHeight(font: *mut c_void) -> GLfloat {
    stroke_font_of(font, "glutStrokeHeight").map_or(0.0, |f| f.height)
}
