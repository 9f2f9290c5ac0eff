//! Polygon state: glPolygonStipple and glGetPolygonStipple.

use super::Context;
use crate::abi::enums::*;
use crate::raster::StipplePattern;

/// The stipple is 32 rows of 32 bits, 4 bytes a row (the unpack alignment never pads them).
const STIPPLE_BYTES: usize = 32 * 4;

/// A byte of a bitmap as GL reads it: the first pixel in the most significant bit unless
/// GL_UNPACK_LSB_FIRST (or GL_PACK_LSB_FIRST) says the least.
fn ordered(byte: u8, lsb_first: bool) -> u8 {
    if lsb_first { byte.reverse_bits() } else { byte }
}

impl Context {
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
        self.invalidate();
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
