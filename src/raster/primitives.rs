//! The rasterizer's entry points for triangles, lines and points.
//!
//! Each primitive is moved into raster space (y down from the top of the framebuffer, see
//! `plane.rs`), set up once, and scan converted into the clip rectangle (framebuffer bounds,
//! scissor box and, for tiled callers, a pixel rectangle).

use super::line::{draw_thin_line, wide_line_triangles, is_wide};
use super::plane::{FragmentSink, RasterClip};
use super::point::draw_square_point;
use super::triangle::{RasterPoint, TriangleSetup};
use super::{FragmentShader, Framebuffer, PixelRect, Primitive, RasterVertex, MAX_VARYINGS};

/// Holds scratch state reused across primitives so that drawing allocates nothing (today the
/// rasterizer needs none; the type stays so that callers need not change when it does).
#[derive(Default)]
pub struct Rasterizer {}

/// Moves a vertex from GL window coordinates (y up) into raster space (y down).
fn to_raster<'a>(v: &'a RasterVertex, height: f32) -> RasterPoint<'a> {
    RasterPoint { x: v.x, y: height - v.y, z: v.z, w: v.inv_w, varyings: &v.varyings }
}

/// The clip rectangle in raster space: the framebuffer, cut by the scissor box and `rect` (both
/// in GL window coordinates).
fn raster_clip(fb: &Framebuffer, prim: &Primitive, rect: Option<PixelRect>) -> RasterClip {
    let (w, h) = (fb.width() as i32, fb.height() as i32);
    let mut r = PixelRect { x0: 0, y0: 0, x1: w, y1: h };
    for cut in [prim.ops.scissor, rect].into_iter().flatten() {
        r = PixelRect { x0: r.x0.max(cut.x0), y0: r.y0.max(cut.y0), x1: r.x1.min(cut.x1), y1: r.y1.min(cut.y1) };
    }
    // A scissor box far outside the window leaves an empty rectangle anywhere in i32; keep it
    // inside the framebuffer so that flipping y cannot overflow.
    let r = PixelRect { x0: r.x0.clamp(0, w), y0: r.y0.clamp(0, h), x1: r.x1.clamp(0, w), y1: r.y1.clamp(0, h) };
    RasterClip { min_x: r.x0, max_x: r.x1, min_y: h - r.y1, max_y: h - r.y0 }
}

fn varying_count(prim: &Primitive) -> usize {
    prim.varying_count.min(MAX_VARYINGS)
}

impl Rasterizer {
    pub fn new() -> Self {
        Rasterizer {}
    }

    /// Fills a triangle. Either winding is accepted; culling is the caller's business.
    pub fn triangle<S: FragmentShader>(
        &mut self,
        fb: &mut Framebuffer,
        v: &[RasterVertex; 3],
        prim: &Primitive,
        shader: &S,
    ) {
        self.triangle_in_rect(fb, v, prim, shader, None);
    }

    /// Fills the part of a triangle inside `rect` (GL window coordinates), or all of it for
    /// `None`. A pixel gets the same value whichever rectangle it is drawn in, so a frame can
    /// be split into tiles drawn separately.
    pub fn triangle_in_rect<S: FragmentShader>(
        &mut self,
        fb: &mut Framebuffer,
        v: &[RasterVertex; 3],
        prim: &Primitive,
        shader: &S,
        rect: Option<PixelRect>,
    ) {
        let h = fb.height() as f32;
        let points = [to_raster(&v[0], h), to_raster(&v[1], h), to_raster(&v[2], h)];
        let Some(setup) = TriangleSetup::new(&points, prim.shading, varying_count(prim)) else { return };
        let clip = raster_clip(fb, prim, rect);
        setup.rasterize(&mut FragmentSink { fb, ops: prim.ops, shader, clip });
    }

    /// Draws a line segment of the given width. As in softpipe, widths below 1.5 give a thin
    /// Bresenham line without its last pixel; wider lines are a rectangle of exactly `width`
    /// (not rounded) across the minor axis, drawn as two triangles.
    pub fn line<S: FragmentShader>(
        &mut self,
        fb: &mut Framebuffer,
        v: &[RasterVertex; 2],
        width: f32,
        prim: &Primitive,
        shader: &S,
    ) {
        self.line_in_rect(fb, v, width, prim, shader, None);
    }

    /// [`Rasterizer::line`] restricted to `rect`, like [`Rasterizer::triangle_in_rect`].
    pub fn line_in_rect<S: FragmentShader>(
        &mut self,
        fb: &mut Framebuffer,
        v: &[RasterVertex; 2],
        width: f32,
        prim: &Primitive,
        shader: &S,
        rect: Option<PixelRect>,
    ) {
        let h = fb.height() as f32;
        let ends = [to_raster(&v[0], h), to_raster(&v[1], h)];
        let clip = raster_clip(fb, prim, rect);
        let count = varying_count(prim);
        let mut sink = FragmentSink { fb, ops: prim.ops, shader, clip };
        if is_wide(width) {
            for tri in wide_line_triangles(&ends, width) {
                if let Some(setup) = TriangleSetup::new(&tri, prim.shading, count) {
                    setup.rasterize(&mut sink);
                }
            }
        } else {
            draw_thin_line(&ends, prim.shading, count, &mut sink);
        }
    }

    /// Draws a square (non-smooth) point of `size` pixels.
    pub fn point<S: FragmentShader>(
        &mut self,
        fb: &mut Framebuffer,
        v: &RasterVertex,
        size: f32,
        prim: &Primitive,
        shader: &S,
    ) {
        self.point_in_rect(fb, v, size, prim, shader, None);
    }

    /// [`Rasterizer::point`] restricted to `rect`, like [`Rasterizer::triangle_in_rect`].
    pub fn point_in_rect<S: FragmentShader>(
        &mut self,
        fb: &mut Framebuffer,
        v: &RasterVertex,
        size: f32,
        prim: &Primitive,
        shader: &S,
        rect: Option<PixelRect>,
    ) {
        let p = to_raster(v, fb.height() as f32);
        let clip = raster_clip(fb, prim, rect);
        let count = varying_count(prim);
        draw_square_point(&p, size, prim.shading, count, &mut FragmentSink { fb, ops: prim.ops, shader, clip });
    }
}
