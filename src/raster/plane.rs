//! Plane equations of interpolated values and the fragment loop that evaluates them.
//!
//! Everything here works in *raster space*: x to the right, y downwards from the top edge of the
//! framebuffer, pixel centres at half-integers. This is the space softpipe rasterizes in (Gallium
//! puts the origin at the top for window-system buffers, so the GL viewport is flipped), and its
//! float rounding only matches ours if we compute in the same space. Raster row `r` is
//! framebuffer row `height - 1 - r`.
//!
//! Values are evaluated exactly as softpipe does, per 2x2 quad: for the quad whose top-left
//! pixel is at the even coordinates (qx, qy), `base = (a0 + dadx*qx) + dady*qy`, and a pixel
//! adds `dadx` if it is in the right column, then `dady` if it is in the bottom row. The value of
//! a pixel therefore depends only on its own coordinates, never on where a span or tile starts.

use super::{channel_to_u8, fragment_depth_to_u24, FragmentOps, FragmentShader, Framebuffer, MAX_VARYINGS};

/// `a(x, y) = a0 + dadx * x + dady * y`, with `a0` the value at the centre of pixel (0, 0).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Plane {
    pub a0: f32,
    pub dadx: f32,
    pub dady: f32,
}

impl Plane {
    pub fn constant(value: f32) -> Plane {
        Plane { a0: value, dadx: 0.0, dady: 0.0 }
    }

    /// The part of the quad's base value that is the same for the whole quad row.
    #[inline(always)]
    pub(crate) fn row_term(&self, quad_y: f32) -> f32 {
        self.dady * quad_y
    }

    /// The value at pixel `x` of a row whose quad-row term is `row_term`.
    #[inline(always)]
    pub(crate) fn at(&self, x: i32, row_term: f32, bottom_of_quad: bool) -> f32 {
        let quad_x = (x & !1) as f32;
        let mut v = (self.a0 + self.dadx * quad_x) + row_term;
        if x & 1 != 0 {
            v += self.dadx;
        }
        if bottom_of_quad {
            v += self.dady;
        }
        v
    }
}

/// The planes of everything a primitive interpolates.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Interpolants {
    /// Window depth, interpolated linearly in screen space.
    pub z: Plane,
    /// 1/w, interpolated linearly in screen space.
    pub w: Plane,
    /// Varyings premultiplied by 1/w when `perspective`, else the values themselves.
    pub varyings: [Plane; MAX_VARYINGS],
    pub count: usize,
    /// Whether a varying's plane value is divided by the interpolated 1/w (smooth shading).
    pub perspective: bool,
}

impl Interpolants {
    pub fn flat(z: Plane, w: Plane, values: &[f32; MAX_VARYINGS], count: usize) -> Interpolants {
        let mut varyings = [Plane::default(); MAX_VARYINGS];
        for (p, &v) in varyings.iter_mut().zip(values.iter()).take(count) {
            *p = Plane::constant(v);
        }
        Interpolants { z, w, varyings, count, perspective: false }
    }
}

/// A clip rectangle in raster space, `min <= coordinate < max`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct RasterClip {
    pub min_x: i32,
    pub max_x: i32,
    pub min_y: i32,
    pub max_y: i32,
}

impl RasterClip {
    #[inline]
    pub fn contains(&self, x: i32, y: i32) -> bool {
        x >= self.min_x && x < self.max_x && y >= self.min_y && y < self.max_y
    }

    pub fn is_empty(&self) -> bool {
        self.min_x >= self.max_x || self.min_y >= self.max_y
    }
}

/// Where fragments go: the framebuffer, the per-fragment operations and the shader.
pub(crate) struct FragmentSink<'a, S: FragmentShader> {
    pub fb: &'a mut Framebuffer,
    pub ops: &'a FragmentOps,
    pub shader: &'a S,
    pub clip: RasterClip,
}

impl<S: FragmentShader> FragmentSink<'_, S> {
    /// Shades pixels `x0 <= x < x1` of raster row `row`; the caller has clipped them.
    #[inline]
    pub fn span(&mut self, interp: &Interpolants, row: i32, x0: i32, x1: i32) {
        if self.ops.needs_full_path() {
            return super::fragment_ops::span_with_ops(self, interp, row, x0, x1);
        }
        let quad_y = (row & !1) as f32;
        let bottom = row & 1 != 0;
        let width = self.fb.width();
        let row_start = (self.fb.height() - 1 - row as usize) * width;
        let z_row = interp.z.row_term(quad_y);
        let w_row = interp.w.row_term(quad_y);
        let mut varying_rows = [0.0f32; MAX_VARYINGS];
        let n = interp.count;
        for (t, p) in varying_rows.iter_mut().zip(interp.varyings.iter()).take(n) {
            *t = p.row_term(quad_y);
        }
        let depth_test = self.ops.depth_test;
        let depth_write = self.ops.depth_write;
        let mut values = [0.0f32; MAX_VARYINGS];
        for x in x0..x1 {
            let idx = row_start + x as usize;
            if let Some(func) = depth_test {
                let z = fragment_depth_to_u24(interp.z.at(x, z_row, bottom));
                let stored = &mut self.fb.depth[idx];
                if !func.passes(z, *stored) {
                    continue;
                }
                if depth_write {
                    *stored = z;
                }
            }
            if interp.perspective {
                let w = interp.w.at(x, w_row, bottom);
                for i in 0..n {
                    values[i] = interp.varyings[i].at(x, varying_rows[i], bottom) / w;
                }
            } else {
                for i in 0..n {
                    values[i] = interp.varyings[i].at(x, varying_rows[i], bottom);
                }
            }
            let rgba = self.shader.shade(&values);
            write_color(&mut self.fb.color[idx], rgba, self.ops.color_mask);
        }
    }

    /// Shades one pixel if it is inside the clip rectangle.
    #[inline]
    pub fn pixel(&mut self, interp: &Interpolants, x: i32, row: i32) {
        if self.clip.contains(x, row) {
            self.span(interp, row, x, x + 1);
        }
    }
}

#[inline(always)]
fn write_color(px: &mut [u8; 4], rgba: [f32; 4], mask: [bool; 4]) {
    for c in 0..4 {
        if mask[c] {
            px[c] = channel_to_u8(rgba[c]);
        }
    }
}
