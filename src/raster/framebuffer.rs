//! The pixels a context draws into: RGBA8 colour, 24-bit depth and 8-bit stencil.

use super::clear::Clear;
use super::deferred::{Deferred, MeshTriangle, Pixels, PixelsMut, RasterState, StateId};
use super::presented::PresentedFrame;
use std::mem::take;
use std::ops::Range;
use std::sync::Arc;

use super::memory::{try_filled, OutOfMemory};
use super::{channel_to_u8, clear_depth_to_u24, PixelRect, RasterVertex, Shading};

/// Row 0 is the bottom row, as in GL window coordinates.
///
/// Primitives can be queued on the framebuffer ([`Framebuffer::queue_triangle`] and friends)
/// and are drawn later, on several threads (see `deferred.rs`); so are clears. Whoever reads
/// or writes `color`, `depth` or `stencil` directly must call [`Framebuffer::finish`] first.
pub struct Framebuffer {
    width: usize,
    height: usize,
    pub color: Vec<[u8; 4]>,
    pub depth: Vec<u32>,
    pub stencil: Vec<u8>,
    queue: Deferred,
    /// The frame last presented (see `presented.rs`), kept to be filled again by the next.
    presented: Option<Arc<PresentedFrame>>,
    /// Something was queued or the arrays were handed out since [`Framebuffer::take_drawn`]
    /// last looked: a window system showing the colour buffer copies it only then.
    drawn: bool,
}

impl Framebuffer {
    /// A framebuffer of a size known to be small (tests, glint's own scenes).
    pub fn new(width: usize, height: usize) -> Self {
        Self::try_new(width, height).expect("a small framebuffer")
    }

    /// A framebuffer of the size a program asked for, or [`OutOfMemory`] (for its colour, depth
    /// and stencil together) when the machine cannot give it.
    pub fn try_new(width: usize, height: usize) -> Result<Self, OutOfMemory> {
        let n = width.checked_mul(height).ok_or(OutOfMemory { bytes: usize::MAX })?;
        let whole = |_| OutOfMemory { bytes: n.saturating_mul(9) };
        let (color, depth, stencil) = (try_filled(n, [0; 4]).map_err(whole)?, try_filled(n, 0xFF_FFFF).map_err(whole)?, try_filled(n, 0).map_err(whole)?);
        Ok(Framebuffer { width, height, color, depth, stencil, queue: Deferred::new(height), presented: None, drawn: false })
    }

    /// Draws everything queued and frees the registered states. The last queue too goes to the
    /// background drawer, which this thread then helps: bands are claimed one at a time by
    /// whichever thread is free, rather than dealt out in advance.
    pub fn finish(&mut self) {
        self.drawn = true;
        self.start_background_draw();
        self.collect_background_draw();
        // Draws what is left (the whole queue when there is no background drawer), and frees
        // the states.
        self.draw_queue(true);
    }

    /// Hands the queue to the background drawer, lending it the pixels unless it holds them
    /// already; false (queue untouched) when there is none.
    fn start_background_draw(&mut self) -> bool {
        let (color, depth, stencil) = (&mut self.color, &mut self.depth, &mut self.stencil);
        let take_pixels = || Pixels { color: take(color), depth: take(depth), stencil: take(stencil) };
        self.queue.draw_in_background(take_pixels, self.width, self.height)
    }

    fn draw_queue(&mut self, free_states: bool) {
        let pixels = PixelsMut { color: &mut self.color, depth: &mut self.depth, stencil: &mut self.stencil };
        self.queue.draw(pixels, self.width, self.height, free_states);
    }

    /// Draws the queues in the background to the end, if any, and takes the pixels back.
    fn collect_background_draw(&mut self) {
        if let Some(Pixels { color, depth, stencil }) = self.queue.collect() {
            (self.color, self.depth, self.stencil) = (color, depth, stencil);
        }
    }

    /// How many threads draw the queue (1 draws it on the calling thread). The default is
    /// GLINT_THREADS, or the number of cores.
    pub fn set_threads(&mut self, threads: usize) {
        self.queue.set_threads(threads);
    }

    /// Registers the fragment state of primitives about to be queued.
    pub fn register_state(&mut self, state: RasterState) -> StateId {
        if self.queue.states_full() {
            self.finish();
        }
        self.queue.register(state)
    }

    /// Whether `id` can still be used for queueing; once not, register the state again.
    pub fn is_state_valid(&self, id: StateId) -> bool {
        self.queue.is_valid(id)
    }

    /// Queues a triangle (GL window coordinates; either winding, culling is the caller's). By
    /// reference, so that vertices shared by several triangles need not be gathered into a
    /// copy of each; the queue copies the floats the state rasterizes.
    #[inline(always)]
    pub fn queue_triangle(&mut self, v: [&RasterVertex; 3], shading: Shading, state: StateId) {
        self.make_room();
        self.queue.triangle(v, shading, state);
    }

    /// The bands of the queue that the triangle `v` (GL window coordinates) may touch, for
    /// a [`MeshTriangle`]; none when it certainly draws nothing (then it need not be queued).
    #[inline(always)]
    pub fn triangle_bands(&self, v: [&RasterVertex; 3]) -> Range<usize> {
        self.queue.triangle_bands(v)
    }

    /// Whether [`Framebuffer::queue_triangle_mesh`] may be used (not for a framebuffer 2^21
    /// rows high or more, whose bands a [`MeshTriangle`] cannot name).
    pub fn takes_meshes(&self) -> bool {
        self.queue.takes_meshes()
    }

    /// Queues `triangles` over `vertices` (GL window coordinates, at most
    /// [`super::MESH_VERTICES`]), each with its bands from [`Framebuffer::triangle_bands`]
    /// (not empty) and `bands` all of them: drawn as [`Framebuffer::queue_triangle`] would
    /// draw them in turn, but each vertex copied once however many triangles share it.
    pub fn queue_triangle_mesh(&mut self, vertices: &[RasterVertex], triangles: &[MeshTriangle], bands: Range<usize>, shading: Shading, state: StateId) {
        self.make_room();
        self.queue.triangle_mesh(vertices, triangles, bands, shading, state);
    }

    /// Presents the frame: queues a copy of the colour buffer, as it is once everything queued
    /// so far is drawn, into the presented frame, and hands the queue to the background drawer.
    /// It waits only for the frame presented before this one (see [`Deferred::end_frame`]);
    /// with one thread the frame is drawn now. False, with everything queued drawn, when the
    /// memory for the copy cannot be had: the caller reads the colour buffer itself then.
    pub fn present(&mut self) -> bool {
        let (width, height) = (self.width, self.height);
        // A frame kept from before a resize is replaced by one of the new size.
        let frame = match self.presented.take().filter(|frame| frame.size() == (width, height)) {
            Some(frame) => frame,
            None => match PresentedFrame::try_new(width, height) {
                Ok(frame) => Arc::new(frame),
                Err(_) => {
                    self.finish();
                    return false;
                }
            },
        };
        self.presented = Some(frame.clone());
        self.make_room();
        self.queue.present(frame);
        if self.start_background_draw() {
            self.queue.end_frame();
        } else {
            self.collect_background_draw();
            self.draw_queue(false);
        }
        true
    }

    /// The frame last presented: its width, height and pixels (rows bottom first), once
    /// everything queued is drawn; `None` when no frame was presented (or a drawer that died
    /// still holds it).
    pub fn presented(&mut self) -> Option<(usize, usize, &[[u8; 4]])> {
        self.finish();
        let frame = Arc::get_mut(self.presented.as_mut()?)?;
        let (width, height) = frame.size();
        Some((width, height, frame.color()))
    }

    /// Queues a line segment of `width` pixels, drawn as [`super::Rasterizer::line`] does.
    pub fn queue_line(&mut self, v: &[RasterVertex; 2], width: f32, shading: Shading, state: StateId) {
        self.make_room();
        self.queue.line(v, width, shading, state);
    }

    /// Queues a square point of `size` pixels.
    pub fn queue_point(&mut self, v: &RasterVertex, size: f32, shading: Shading, state: StateId) {
        self.make_room();
        self.queue.point(v, size, shading, state);
    }

    /// Draws a full queue, keeping the states that queued primitives still refer to. The queue
    /// is drawn in the background while the next one fills, each band after the queue before
    /// has drawn it (so every pixel still sees the primitives in submission order); the pixels
    /// are the drawer's until [`Framebuffer::finish`] takes them back.
    #[inline(always)]
    fn make_room(&mut self) {
        self.drawn = true;
        if self.queue.is_full() {
            self.hand_over_full_queue();
        }
    }

    #[cold]
    #[inline(never)]
    fn hand_over_full_queue(&mut self) {
        if !self.start_background_draw() {
            self.collect_background_draw();
            self.draw_queue(false);
        }
    }

    /// Whether anything was queued, or [`Framebuffer::finish`] called (as everyone who reads or
    /// writes the arrays does), since the last call.
    pub fn take_drawn(&mut self) -> bool {
        std::mem::take(&mut self.drawn)
    }

    pub fn width(&self) -> usize {
        self.width
    }

    pub fn height(&self) -> usize {
        self.height
    }

    /// Changes the size; the contents become undefined (here: cleared), as with a resized window.
    /// When the memory for the new size cannot be had, the framebuffer stays as it was.
    pub fn try_resize(&mut self, width: usize, height: usize) -> Result<(), OutOfMemory> {
        let threads = self.queue.threads();
        // The frame presented last stays what it was (drawn to the end first).
        self.finish();
        let presented = self.presented.take();
        // The old buffers go first, so that a window grows within the memory of old and new.
        let old_size = (self.width, self.height);
        *self = Framebuffer::new(0, 0);
        let result = Framebuffer::try_new(width, height);
        let failed = result.as_ref().err().copied();
        *self = result.or_else(|_| Framebuffer::try_new(old_size.0, old_size.1))?;
        self.set_threads(threads);
        self.presented = presented;
        failed.map_or(Ok(()), Err)
    }

    /// The rectangle a clear touches: the whole buffer, cut by the scissor box when it is on.
    fn clear_rect(&self, scissor: Option<PixelRect>) -> PixelRect {
        let full = PixelRect { x0: 0, y0: 0, x1: self.width as i32, y1: self.height as i32 };
        match scissor {
            None => full,
            Some(s) => PixelRect {
                x0: s.x0.clamp(0, full.x1),
                y0: s.y0.clamp(0, full.y1),
                x1: s.x1.clamp(0, full.x1),
                y1: s.y1.clamp(0, full.y1),
            },
        }
    }

    /// glClear on the colour array: the channels whose `mask` is set.
    pub fn clear_color(&mut self, rgba: [f32; 4], mask: [bool; 4], scissor: Option<PixelRect>) {
        self.queue_clear(Clear::Color { value: rgba.map(channel_to_u8), mask }, scissor);
    }

    pub fn clear_depth(&mut self, depth: f64, scissor: Option<PixelRect>) {
        self.queue_clear(Clear::Depth(clear_depth_to_u24(depth)), scissor);
    }

    /// glClear on the stencil array: the bits whose `write_mask` is set.
    pub fn clear_stencil(&mut self, value: u8, write_mask: u8, scissor: Option<PixelRect>) {
        self.queue_clear(Clear::Stencil { value, mask: write_mask }, scissor);
    }

    /// Queues a clear like a primitive (see `clear.rs`).
    fn queue_clear(&mut self, clear: Clear, scissor: Option<PixelRect>) {
        let r = self.clear_rect(scissor);
        if r.x0 < r.x1 && r.y0 < r.y1 {
            self.make_room();
            self.queue.clear(clear, r);
        }
    }

    /// The colour of pixel (x, y), or `None` outside the buffer. Call [`Framebuffer::finish`]
    /// first if primitives may be queued.
    pub fn pixel(&self, x: usize, y: usize) -> Option<[u8; 4]> {
        if x < self.width && y < self.height { self.color.get(y * self.width + x).copied() } else { None }
    }
}
