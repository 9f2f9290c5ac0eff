//! Plane equations of the values a primitive interpolates, in raster space.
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

use super::MAX_VARYINGS;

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
    /// No planes yet: every one zero, for the set-up to write in place.
    #[inline(always)]
    pub fn empty() -> Interpolants {
        Interpolants { z: Plane::default(), w: Plane::default(), varyings: [Plane::default(); MAX_VARYINGS], count: 0, perspective: false }
    }

    /// Constant planes of the first `count` of `values` (the others are left as they are).
    #[inline(always)]
    pub fn set_flat(&mut self, z: Plane, w: Plane, values: &[f32], count: usize) {
        let count = count.min(MAX_VARYINGS);
        (self.z, self.w, self.count, self.perspective) = (z, w, count, false);
        for (p, &v) in self.varyings[..count].iter_mut().zip(values) {
            *p = Plane::constant(v);
        }
    }

    /// [`Self::set_flat`] into planes of their own.
    pub fn flat(z: Plane, w: Plane, values: &[f32], count: usize) -> Interpolants {
        let mut interp = Interpolants::empty();
        interp.set_flat(z, w, values, count);
        interp
    }
}

