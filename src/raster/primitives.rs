//! The rasterizer's entry points for triangles, lines and points.
//!
//! Each primitive is moved into raster space (y down from the top of the framebuffer, see
//! `planes.rs`), set up once, and scan converted into the clip rectangle (framebuffer bounds,
//! scissor box and, for tiled callers, a pixel rectangle).

use super::line::{draw_thin_line, is_wide, wide_line_triangles};
use super::fragment_queue::FragmentQueue;
use super::fragment_loop::{FragmentSink, PixelTarget, RasterClip};
use super::point::draw_square_point;
use super::triangle::{draw_binned_triangle, draw_triangle, RasterPoint, TriangleBatch};
use super::{FragmentOps, FragmentShader, PixelRect, SampleCounter, Shading, MAX_VARYINGS};
#[cfg(test)]
use super::{Framebuffer, Primitive, RasterVertex};

/// Draws primitives at once, primitive by primitive: the reference the tests hold the queued
/// band jobs against. GL contexts queue theirs on the framebuffer (see
/// [`Framebuffer::queue_triangle`]), which draws them the same way band by band.
#[cfg(test)]
#[derive(Default)]
pub struct Rasterizer {
    scratch: Scratch,
}

/// A drawing thread's working storage, made once per thread and lent to each run of
/// primitives it draws (each run leaves it empty): the fragments of a queued shader and the
/// triangles set up and waiting to be walked. Both are large (room for every varying), so
/// making them once rather than per run saves clearing and moving them.
pub(crate) struct Scratch {
    fragments: FragmentQueue,
    triangles: TriangleBatch,
}

impl Scratch {
    pub fn new() -> Self {
        Scratch { fragments: FragmentQueue::new(), triangles: TriangleBatch::new() }
    }
}

impl Default for Scratch {
    fn default() -> Self {
        Self::new()
    }
}

/// Moves a vertex from GL window coordinates (y up) into raster space (y down).
#[cfg(test)]
pub(crate) fn to_raster(v: &RasterVertex, height: f32) -> RasterPoint<'_> {
    RasterPoint { x: v.x, y: height - v.y, z: v.z, w: v.inv_w, varyings: &v.varyings }
}

/// The clip rectangle in raster space: the framebuffer of `height` rows and `width` columns,
/// cut by the scissor box and `rect` (both in GL window coordinates).
pub(crate) fn raster_clip(width: usize, height: usize, scissor: Option<PixelRect>, rect: Option<PixelRect>) -> RasterClip {
    let (w, h) = (width as i32, height as i32);
    let mut r = PixelRect { x0: 0, y0: 0, x1: w, y1: h };
    for cut in [scissor, rect].into_iter().flatten() {
        r = PixelRect { x0: r.x0.max(cut.x0), y0: r.y0.max(cut.y0), x1: r.x1.min(cut.x1), y1: r.y1.min(cut.y1) };
    }
    // A scissor box far outside the window leaves an empty rectangle anywhere in i32; keep it
    // inside the framebuffer so that flipping y cannot overflow.
    let r = PixelRect { x0: r.x0.clamp(0, w), y0: r.y0.clamp(0, h), x1: r.x1.clamp(0, w), y1: r.y1.clamp(0, h) };
    RasterClip { min_x: r.x0, max_x: r.x1, min_y: h - r.y1, max_y: h - r.y0 }
}

/// What every primitive draw needs: where the pixels go and how fragments are treated. Made
/// once for a run of primitives (not once per primitive: the sink is a dozen words).
pub(crate) struct DrawInto<'a, S: FragmentShader> {
    pub sink: FragmentSink<'a, S>,
    pub varying_count: usize,
    /// Binned triangles set up and waiting to be walked: walked before any other primitive
    /// draws, and when this is dropped.
    batch: &'a mut TriangleBatch,
}

impl<'a, S: FragmentShader> DrawInto<'a, S> {
    /// `scratch` is empty; it is lent for the run (and empty again after it).
    #[cfg(test)]
    pub fn new(target: PixelTarget<'a>, ops: &'a FragmentOps, shader: &'a S, clip: RasterClip, varying_count: usize, scratch: &'a mut Scratch) -> Self {
        Self::counting(target, ops, None, shader, clip, varying_count, scratch)
    }

    /// [`DrawInto::new`] adding the fragments that pass the depth and stencil tests to
    /// `samples` (an occlusion query's).
    pub fn counting(target: PixelTarget<'a>, ops: &'a FragmentOps, samples: Option<&'a SampleCounter>, shader: &'a S, clip: RasterClip, varying_count: usize, scratch: &'a mut Scratch) -> Self {
        let Scratch { fragments: queue, triangles: batch } = scratch;
        if S::QUEUED {
            queue.begin_run();
        }
        // Clamped once here, not per primitive.
        DrawInto { sink: FragmentSink { target, ops, shader, clip, queue, samples, samples_passed: 0 }, varying_count: varying_count.min(MAX_VARYINGS), batch }
    }
}

impl<S: FragmentShader> Drop for DrawInto<'_, S> {
    fn drop(&mut self) {
        self.batch.flush(&mut self.sink);
        self.sink.finish();
    }
}

impl<S: FragmentShader> DrawInto<'_, S> {
    fn count(&self) -> usize {
        self.varying_count
    }

    #[cfg(test)]
    pub fn triangle(&mut self, v: &[RasterVertex; 3], shading: Shading) {
        if self.sink.clip.is_empty() {
            return;
        }
        let h = self.sink.target.height as f32;
        self.raster_triangle::<false>(&[to_raster(&v[0], h), to_raster(&v[1], h), to_raster(&v[2], h)], shading);
    }

    /// [`DrawInto::triangle`] for vertices already in raster space. Always inlined, so that a
    /// band job compiled for AVX2 sets its triangles up in AVX2 too, with the AVX2 set-up
    /// when `AVX2` (which only a caller compiled for AVX2 may ask for). The clip rectangle
    /// is not tested for being empty here, once per triangle: a band job's never is, and
    /// [`DrawInto::triangle`] tests it.
    #[inline(always)]
    pub fn raster_triangle<const AVX2: bool>(&mut self, points: &[RasterPoint; 3], shading: Shading) {
        let count = self.count();
        draw_binned_triangle::<S, AVX2>(points, shading, count, &mut self.sink, &mut self.batch);
    }

    #[cfg(test)]
    pub fn line(&mut self, v: &[RasterVertex; 2], width: f32, shading: Shading) {
        let h = self.sink.target.height as f32;
        self.raster_line(&[to_raster(&v[0], h), to_raster(&v[1], h)], width, shading);
    }

    /// [`DrawInto::line`] for end points already in raster space.
    pub fn raster_line(&mut self, ends: &[RasterPoint; 2], width: f32, shading: Shading) {
        self.batch.flush(&mut self.sink);
        if self.sink.clip.is_empty() {
            return;
        }
        let count = self.count();
        if is_wide(width) {
            for tri in wide_line_triangles(ends, width) {
                draw_triangle(&tri, shading, count, &mut self.sink, &mut self.batch);
            }
            self.batch.flush(&mut self.sink);
        } else {
            draw_thin_line(ends, shading, count, &mut self.sink);
        }
    }

    #[cfg(test)]
    pub fn point(&mut self, v: &RasterVertex, size: f32, shading: Shading) {
        self.raster_point(&to_raster(v, self.sink.target.height as f32), size, shading);
    }

    /// [`DrawInto::point`] for a point already in raster space.
    pub fn raster_point(&mut self, p: &RasterPoint, size: f32, shading: Shading) {
        self.batch.flush(&mut self.sink);
        if self.sink.clip.is_empty() {
            return;
        }
        let count = self.count();
        draw_square_point(p, size, shading, count, &mut self.sink);
    }
}

#[cfg(test)]
impl Rasterizer {
    pub fn new() -> Self {
        Rasterizer::default()
    }

    fn into<'a, S: FragmentShader>(&'a mut self, fb: &'a mut Framebuffer, prim: &'a Primitive, shader: &'a S, rect: Option<PixelRect>) -> DrawInto<'a, S> {
        // Anything queued earlier is drawn first, so that the order of primitives is kept.
        fb.finish();
        let clip = raster_clip(fb.width(), fb.height(), prim.ops.scissor, rect);
        DrawInto::new(PixelTarget::whole(fb), prim.ops, shader, clip, prim.varying_count, &mut self.scratch)
    }

    /// Fills a triangle. Either winding is accepted; culling is the caller's business.
    pub fn triangle<S: FragmentShader>(&mut self, fb: &mut Framebuffer, v: &[RasterVertex; 3], prim: &Primitive, shader: &S) {
        self.triangle_in_rect(fb, v, prim, shader, None);
    }

    /// Fills the part of a triangle inside `rect` (GL window coordinates), or all of it for
    /// `None`. A pixel gets the same value whichever rectangle it is drawn in, so a frame can
    /// be split into tiles drawn separately.
    pub fn triangle_in_rect<S: FragmentShader>(&mut self, fb: &mut Framebuffer, v: &[RasterVertex; 3], prim: &Primitive, shader: &S, rect: Option<PixelRect>) {
        self.into(fb, prim, shader, rect).triangle(v, prim.shading);
    }

    /// Draws a line segment of the given width. As in softpipe, widths below 1.5 give a thin
    /// Bresenham line without its last pixel; wider lines are a rectangle of exactly `width`
    /// (not rounded) across the minor axis, drawn as two triangles.
    pub fn line<S: FragmentShader>(&mut self, fb: &mut Framebuffer, v: &[RasterVertex; 2], width: f32, prim: &Primitive, shader: &S) {
        self.line_in_rect(fb, v, width, prim, shader, None);
    }

    /// [`Rasterizer::line`] restricted to `rect`, like [`Rasterizer::triangle_in_rect`].
    pub fn line_in_rect<S: FragmentShader>(&mut self, fb: &mut Framebuffer, v: &[RasterVertex; 2], width: f32, prim: &Primitive, shader: &S, rect: Option<PixelRect>) {
        self.into(fb, prim, shader, rect).line(v, width, prim.shading);
    }

    /// Draws a square (non-smooth) point of `size` pixels.
    pub fn point<S: FragmentShader>(&mut self, fb: &mut Framebuffer, v: &RasterVertex, size: f32, prim: &Primitive, shader: &S) {
        self.point_in_rect(fb, v, size, prim, shader, None);
    }

    /// [`Rasterizer::point`] restricted to `rect`, like [`Rasterizer::triangle_in_rect`].
    pub fn point_in_rect<S: FragmentShader>(&mut self, fb: &mut Framebuffer, v: &RasterVertex, size: f32, prim: &Primitive, shader: &S, rect: Option<PixelRect>) {
        self.into(fb, prim, shader, rect).point(v, size, prim.shading);
    }
}
