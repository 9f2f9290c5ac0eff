//! Polygon and line state: glPolygonMode, glPolygonOffset, glLineStipple, glEdgeFlag,
//! glPolygonStipple and glGetPolygonStipple.

use super::get::Values;
use super::plans::Derived;
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::raster::{LineStipple, StipplePattern};
use crate::vertex::offset::PolygonOffset;

/// GL_POLYGON_OFFSET_BIAS_EXT (the other names of GL_EXT_polygon_offset are those of GL 1.1).
const GL_POLYGON_OFFSET_BIAS_EXT: GLenum = 0x8039;
/// The largest value of the 24-bit depth buffer.
const DEPTH_MAX: f32 = ((1 << 24) - 1) as f32;
use crate::vertex::unfilled::{FillMode, PolygonModes};

/// glPolygonMode, glPolygonOffset and glLineStipple as GL keeps them.
#[derive(Clone, Debug, PartialEq)]
pub struct PolygonState {
    pub front_mode: GLenum,
    pub back_mode: GLenum,
    pub offset_factor: f32,
    pub offset_units: f32,
    pub line_stipple_pattern: u16,
    /// Clamped to 1..=256 when set.
    pub line_stipple_repeat: i32,
}

impl Default for PolygonState {
    fn default() -> Self {
        PolygonState { front_mode: GL_FILL, back_mode: GL_FILL, offset_factor: 0.0, offset_units: 0.0, line_stipple_pattern: 0xFFFF, line_stipple_repeat: 1 }
    }
}

fn fill_mode(mode: GLenum) -> FillMode {
    match mode {
        GL_LINE => FillMode::Line,
        GL_POINT => FillMode::Point,
        _ => FillMode::Fill,
    }
}

/// The stipple is 32 rows of 32 bits, 4 bytes a row (the unpack alignment never pads them).
const STIPPLE_BYTES: usize = 32 * 4;

/// A byte of a bitmap as GL reads it: the first pixel in the most significant bit unless
/// GL_UNPACK_LSB_FIRST (or GL_PACK_LSB_FIRST) says the least.
fn ordered(byte: u8, lsb_first: bool) -> u8 {
    if lsb_first { byte.reverse_bits() } else { byte }
}

impl Context {
    /// glPolygonMode(face, mode).
    pub fn polygon_mode(&mut self, face: GLenum, mode: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if !matches!(face, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK) || !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return self.record_error(GL_INVALID_ENUM);
        }
        if face != GL_BACK {
            self.polygon.front_mode = mode;
        }
        if face != GL_FRONT {
            self.polygon.back_mode = mode;
        }
        self.invalidate(Derived::DrawState);
    }

    /// glPolygonOffset(factor, units).
    pub fn polygon_offset(&mut self, factor: f32, units: f32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.polygon.offset_factor = factor;
        self.polygon.offset_units = units;
        self.invalidate(Derived::DrawState);
    }

    /// glPolygonOffsetEXT(factor, bias) (GL_EXT_polygon_offset, the GL 1.0 extension that
    /// glPolygonOffset replaced): the bias is a fraction of the depth range, not a count of
    /// depth steps, so it becomes units as old Mesa converted it, times the depth buffer's
    /// largest value. (Mesa 22 no longer offers the extension.)
    pub fn polygon_offset_ext(&mut self, factor: f32, bias: f32) {
        self.polygon_offset(factor, bias * DEPTH_MAX);
    }

    /// glLineStipple(factor, pattern); the factor is clamped to [1, 256].
    pub fn line_stipple_pattern(&mut self, factor: i32, pattern: u16) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.polygon.line_stipple_repeat = factor.clamp(1, 256);
        self.polygon.line_stipple_pattern = pattern;
        self.invalidate(Derived::DrawState);
    }

    /// glEdgeFlag: allowed between glBegin and glEnd, taken by the following vertices.
    pub fn edge_flag(&mut self, flag: bool) {
        self.current.edge_flag = flag;
    }

    /// The polygon modes the primitive stages draw with.
    pub fn polygon_modes(&self) -> PolygonModes {
        PolygonModes { front: fill_mode(self.polygon.front_mode), back: fill_mode(self.polygon.back_mode) }
    }

    /// The polygon offset, when enabled for some mode.
    pub fn polygon_offset_stage(&self) -> Option<PolygonOffset> {
        let p = &self.polygon;
        let on = |cap| self.caps.is_on(cap);
        PolygonOffset::new(p.offset_factor, p.offset_units, on(GL_POLYGON_OFFSET_FILL), on(GL_POLYGON_OFFSET_LINE), on(GL_POLYGON_OFFSET_POINT))
    }

    /// The line stipple, when GL_LINE_STIPPLE is on.
    pub fn line_stipple(&self) -> Option<LineStipple> {
        let p = &self.polygon;
        self.caps.is_on(GL_LINE_STIPPLE).then_some(LineStipple { pattern: p.line_stipple_pattern, factor: p.line_stipple_repeat as u16 })
    }

    /// glGet of the state here, `None` for other names.
    pub fn get_polygon(&self, pname: GLenum) -> Option<Values> {
        let p = &self.polygon;
        Some(match pname {
            GL_POLYGON_MODE => Values::ints(&[p.front_mode as i32, p.back_mode as i32]),
            GL_POLYGON_OFFSET_FACTOR => Values::floats(&[p.offset_factor]),
            GL_POLYGON_OFFSET_UNITS => Values::floats(&[p.offset_units]),
            GL_POLYGON_OFFSET_BIAS_EXT => Values::floats(&[p.offset_units / DEPTH_MAX]),
            GL_LINE_STIPPLE_PATTERN => Values::ints(&[p.line_stipple_pattern as i32]),
            GL_LINE_STIPPLE_REPEAT => Values::ints(&[p.line_stipple_repeat]),
            GL_EDGE_FLAG => Values::bools(&[self.current.edge_flag]),
            _ => return None,
        })
    }

    /// glPolygonStipple from 128 bytes (row 0 is the bottom row of each 32x32 tile).
    pub fn polygon_stipple(&mut self, bytes: &[u8]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if bytes.len() < STIPPLE_BYTES {
            return self.record_error(GL_INVALID_VALUE);
        }
        let lsb_first = self.pixel_store.unpack.lsb_first;
        for (row, chunk) in self.polygon_stipple.iter_mut().zip(bytes.chunks_exact(4)) {
            *row = u32::from_be_bytes([0, 1, 2, 3].map(|k| ordered(chunk[k], lsb_first)));
        }
        self.invalidate(Derived::DrawState);
    }

    /// glGetPolygonStipple: the pattern as 128 bytes in the pack state's bit order.
    pub fn get_polygon_stipple(&mut self) -> Option<[u8; STIPPLE_BYTES]> {
        if self.refuse_inside_begin_end() {
            return None;
        }
        let lsb_first = self.pixel_store.pack.lsb_first;
        let mut out = [0u8; STIPPLE_BYTES];
        for (chunk, row) in out.chunks_exact_mut(4).zip(self.polygon_stipple.iter()) {
            for (o, b) in chunk.iter_mut().zip(row.to_be_bytes()) {
                *o = ordered(b, lsb_first);
            }
        }
        Some(out)
    }

    /// The stipple the rasterizer applies to polygons, when GL_POLYGON_STIPPLE is on.
    pub fn polygon_stipple_pattern(&self) -> Option<StipplePattern> {
        self.caps.is_on(GL_POLYGON_STIPPLE).then_some(self.polygon_stipple)
    }
}
