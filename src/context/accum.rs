//! The accumulation buffer: glAccum, glClearAccum and the accumulation part of glClear.
//!
//! glint always has one, with 16 signed bits per channel, as the reference (OSMesa, created with
//! accumulation bits 16) does; Mesa keeps it as RGBA SNORM16 and computes glAccum in software
//! with these conversions, which glint reproduces so that results match it:
//! - colour buffer values are read as ubyte * (1/255) and accumulated as
//!   (short)(c * value * 32767), truncated, wrapping like C's float-to-short conversion;
//! - GL_ADD adds (short)(value * 32767), GL_MULT stores (short)(acc * value), both wrapping;
//! - GL_RETURN writes acc * (value / 32767) through the colour mask, rounded like any colour;
//! - a clear stores (int(65535 * c) - 1) / 2 (C integer division).
//! Every operation covers the framebuffer cut by the scissor box, and only acts in GL_RENDER.

use super::select::RenderMode;
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::context::get::Values;
use crate::raster::{channel_to_u8, PixelRect};

/// GL_ACCUM_{RED,GREEN,BLUE,ALPHA}_BITS.
pub const ACCUM_BITS: i32 = 16;

#[derive(Debug, Default)]
pub struct AccumBuffer {
    /// glClearAccum's value (saved by GL_ACCUM_BUFFER_BIT).
    pub clear_value: [f32; 4],
    /// One RGBA value per pixel, row 0 at the bottom; sized to the framebuffer on first use.
    data: Vec<[i16; 4]>,
}

/// C's (short)(float) on x86-64: truncate to a 32-bit integer (0x80000000 when out of range),
/// then keep the low 16 bits.
fn c_float_to_short(x: f32) -> i16 {
    let as_int = if x.is_nan() || x >= 2_147_483_648.0 || x < -2_147_483_648.0 { i32::MIN } else { x as i32 };
    as_int as i16
}

/// Mesa's FLOAT_TO_SHORT for the clear value in [-1, 1].
fn clear_value_to_short(c: f32) -> i16 {
    let scaled = (65535.0f32 * c) as i32;
    ((scaled - 1) / 2) as i16
}

fn unorm8_to_float(c: u8) -> f32 {
    c as f32 * (1.0 / 255.0)
}

impl Context {
    /// glClearAccum: the clear value, clamped to [-1, 1].
    pub fn clear_accum(&mut self, rgba: [f32; 4]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.accum.clear_value = rgba.map(|c| if c.is_nan() { 0.0 } else { c.clamp(-1.0, 1.0) });
    }

    /// The pixels an accumulation operation covers, with the buffer sized to the framebuffer;
    /// `None`, with GL_OUT_OF_MEMORY recorded, when the memory for the buffer cannot be had.
    fn accum_region(&mut self) -> Option<PixelRect> {
        let (w, h) = (self.framebuffer.width(), self.framebuffer.height());
        if self.accum.data.len() != w * h {
            self.accum.data = Vec::new();
            match crate::raster::try_filled(w * h, [0; 4]) {
                Ok(data) => self.accum.data = data,
                Err(_) => {
                    self.record_error(GL_OUT_OF_MEMORY);
                    return None;
                }
            }
        }
        let full = PixelRect { x0: 0, y0: 0, x1: w as i32, y1: h as i32 };
        Some(match self.scissor_rect() {
            None => full,
            Some(s) => PixelRect { x0: s.x0.max(0), y0: s.y0.max(0), x1: s.x1.min(full.x1), y1: s.y1.min(full.y1) },
        })
    }

    /// Calls `f` with the index of every pixel in `r`.
    fn for_each_pixel(&self, r: PixelRect, mut f: impl FnMut(usize)) {
        let width = self.framebuffer.width();
        for y in r.y0..r.y1 {
            for x in r.x0..r.x1 {
                f(y as usize * width + x as usize);
            }
        }
    }

    /// The accumulation part of glClear (called by glClear with GL_ACCUM_BUFFER_BIT).
    pub fn clear_accum_buffer(&mut self) {
        let Some(r) = self.accum_region() else { return };
        let value = self.accum.clear_value.map(clear_value_to_short);
        let mut data = std::mem::take(&mut self.accum.data);
        self.for_each_pixel(r, |i| data[i] = value);
        self.accum.data = data;
    }

    /// glAccum.
    pub fn accum(&mut self, op: GLenum, value: f32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if !matches!(op, GL_ACCUM | GL_LOAD | GL_RETURN | GL_MULT | GL_ADD) {
            return self.record_error(GL_INVALID_ENUM);
        }
        if self.render_modes.mode() != RenderMode::Render {
            return;
        }
        // Queued primitives are drawn before the colour buffer is read or written.
        self.framebuffer.finish();
        let Some(r) = self.accum_region() else { return };
        let mut data = std::mem::take(&mut self.accum.data);
        match op {
            GL_ADD if value != 0.0 => {
                let increment = c_float_to_short(value * 32767.0);
                self.for_each_pixel(r, |i| data[i] = data[i].map(|a| a.wrapping_add(increment)));
            }
            GL_MULT if value != 1.0 => {
                self.for_each_pixel(r, |i| data[i] = data[i].map(|a| c_float_to_short(a as f32 * value)));
            }
            GL_ACCUM if value != 0.0 => self.accumulate_colors(r, value, &mut data, false),
            GL_LOAD => self.accumulate_colors(r, value, &mut data, true),
            GL_RETURN => self.return_accum(r, value, &data),
            _ => {}
        }
        self.accum.data = data;
    }

    /// GL_LOAD (`load`) or GL_ACCUM: the colour buffer times `value`, stored or added.
    fn accumulate_colors(&self, r: PixelRect, value: f32, data: &mut [[i16; 4]], load: bool) {
        let scale = value * 32767.0;
        let color = &self.framebuffer.color;
        self.for_each_pixel(r, |i| {
            let term = color[i].map(|c| c_float_to_short(unorm8_to_float(c) * scale));
            for (a, t) in data[i].iter_mut().zip(term) {
                *a = if load { t } else { a.wrapping_add(t) };
            }
        });
    }

    /// GL_RETURN: the colour buffer becomes the accumulation buffer times `value`, through the
    /// colour mask.
    fn return_accum(&mut self, r: PixelRect, value: f32, data: &[[i16; 4]]) {
        let scale = value / 32767.0;
        let mask = self.state.color_mask;
        let width = self.framebuffer.width();
        let color = &mut self.framebuffer.color;
        for y in r.y0..r.y1 {
            for x in r.x0..r.x1 {
                let i = y as usize * width + x as usize;
                for c in 0..4 {
                    if mask[c] {
                        color[i][c] = channel_to_u8(data[i][c] as f32 * scale);
                    }
                }
            }
        }
    }

    /// The glGet values of the accumulation state.
    pub fn get_accum(&self, pname: GLenum) -> Option<Values> {
        Some(match pname {
            GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => Values::ints(&[ACCUM_BITS]),
            GL_ACCUM_CLEAR_VALUE => Values::normalized(&self.accum.clear_value.map(f64::from)),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_wrap_and_truncate_like_c() {
        assert_eq!(c_float_to_short(32767.9), 32767);
        assert_eq!(c_float_to_short(65534.0), -2);
        assert_eq!(c_float_to_short(-1.5), -1);
        assert_eq!(clear_value_to_short(1.0), 32767);
        assert_eq!(clear_value_to_short(-1.0), -32768);
        assert_eq!(clear_value_to_short(0.0), 0);
    }

    #[test]
    fn load_then_return_gives_the_colour_back() {
        let mut c = Context::new(2, 1);
        c.framebuffer.color[0] = [255, 128, 0, 255];
        c.accum(GL_LOAD, 1.0);
        c.framebuffer.color[0] = [0; 4];
        c.accum(GL_RETURN, 1.0);
        assert_eq!(c.framebuffer.color[0], [255, 128, 0, 255]);
    }
}
