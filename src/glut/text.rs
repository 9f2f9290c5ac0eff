//! GLUT's text calls (glutBitmapCharacter, glutStrokeString, their metrics...): bitmap characters
//! through glBitmap, stroke characters as GL_LINES. The fonts are glint's own (see
//! [`super::fonts`]); a pointer that is not one of the font handles draws nothing and measures
//! 0, with a note on stderr.

use crate::gl::report_once;
use crate::gl::enums::*;
use super::font_handles::font_from_handle;
use crate::gl::types::*;
use super::fonts::{bitmap_font, stroke_font, BitmapFont, BitmapGlyph, StrokeFont};
use super::gl_api::{gl, GlApi};
use std::ffi::{c_int, c_void};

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

pub fn bitmap_character(font: *mut c_void, character: c_int) {
    let Some(font) = bitmap_font_of(font, "glutBitmapCharacter") else { return };
    let (Some(glyph), Some(api)) = (font.glyph(character), gl_or_report("glutBitmapCharacter")) else { return };
    // SAFETY: GL calls with valid enums; the glyph's rows match its size at alignment 1.
    unsafe { with_glyph_unpack_state(api, || draw_bitmap_glyph(api, glyph)) }
}

/// The characters in a row; a newline goes back to where the string started and down one line.
pub fn bitmap_string(font: *mut c_void, text: &[u8]) {
    let Some(font) = bitmap_font_of(font, "glutBitmapString") else { return };
    let Some(api) = gl_or_report("glutBitmapString") else { return };
    // SAFETY: GL calls with valid enums; each glyph's rows match its size at alignment 1.
    unsafe {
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
}

pub fn bitmap_width(font: *mut c_void, character: c_int) -> c_int {
    bitmap_font_of(font, "glutBitmapWidth").and_then(|f| f.glyph(character)).map_or(0, |g| g.advance as c_int)
}

/// The width of the widest line of `text`.
pub fn bitmap_length(font: *mut c_void, text: &[u8]) -> c_int {
    let Some(font) = bitmap_font_of(font, "glutBitmapLength") else { return 0 };
    widest_line(text, |c| font.glyph(c as i32).map_or(0.0, |g| g.advance)) as c_int
}

pub fn bitmap_height(font: *mut c_void) -> c_int {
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

pub fn stroke_character(font: *mut c_void, character: c_int) {
    let Some(font) = stroke_font_of(font, "glutStrokeCharacter") else { return };
    let Some(api) = gl_or_report("glutStrokeCharacter") else { return };
    // SAFETY: GL calls with valid enums.
    unsafe { draw_stroke_character(api, font, character) };
}

/// A newline moves back to where the line started and down by the height.
pub fn stroke_string(font: *mut c_void, text: &[u8]) {
    let Some(font) = stroke_font_of(font, "glutStrokeString") else { return };
    let Some(api) = gl_or_report("glutStrokeString") else { return };
    let mut line_x = 0.0;
    for &c in text {
        // SAFETY: GL calls with valid enums.
        unsafe {
            if c == b'\n' {
                (api.translatef)(-line_x, -font.height, 0.0);
                line_x = 0.0;
            } else {
                line_x += draw_stroke_character(api, font, c as c_int);
            }
        }
    }
}

pub fn stroke_width(font: *mut c_void, character: c_int) -> GLfloat {
    stroke_font_of(font, "glutStrokeWidth").and_then(|f| f.glyph(character)).map_or(0.0, |g| g.advance)
}

/// The width of the widest line of `text`.
pub fn stroke_length(font: *mut c_void, text: &[u8]) -> GLfloat {
    let Some(font) = stroke_font_of(font, "glutStrokeLength") else { return 0.0 };
    widest_line(text, |c| font.glyph(c as i32).map_or(0.0, |g| g.advance))
}

pub fn stroke_height(font: *mut c_void) -> GLfloat {
    stroke_font_of(font, "glutStrokeHeight").map_or(0.0, |f| f.height)
}
