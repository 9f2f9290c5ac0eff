//! Deferred, banded rasterization on several threads.
//!
//! A GL context does not draw its primitives when they are submitted: it queues them on the
//! framebuffer, sorted into bins of [`BAND_ROWS`] framebuffer rows by the rows they may touch.
//! When the queue is drawn (it is full, or something is about to read, clear or resize the
//! framebuffer), every band is drawn on its own, its primitives in submission order, each
//! clipped to the band. A pixel's value does not depend on where a clip rectangle starts (see
//! `plane.rs`), and every pixel sees the same primitives in the same order, so the result is
//! the same, bit for bit, whether the bands are drawn on one thread or on several, and the same
//! as drawing each primitive at once. Drawing band by band also keeps each band's colour and
//! depth in cache while all of the queue's primitives are drawn into it.
//!
//! A queue that fills up is drawn in the background (by a drawer thread and its helpers, and
//! by the context's thread once it needs the pixels back) while the context queues the next
//! one. Queues are drawn one after another, each wholly before the next starts, so this too
//! keeps every pixel's primitives in submission order.

use super::plane::{PixelTarget, RasterClip};
use super::primitives::{raster_clip, DrawInto};
use super::triangle::{misses_every_pixel_centre, RasterPoint, WindowBounds};
use super::{FragmentOps, FragmentShader, PixelRect, RasterVertex, Shading, MAX_VARYINGS};
use std::ops::Range;
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

/// Framebuffer rows per band: small enough to balance two threads on small frames, large
/// enough that a triangle rarely straddles two bands (a straddling triangle is set up once per
/// band). On the bench's spheres scene 16 rows gave 1.40 band jobs per triangle, 32 rows 1.20,
/// and 6% fewer instructions in all.
pub const BAND_ROWS: usize = 32;

/// Primitives queued before the queue is drawn (bounded so that the queue stays in cache).
const QUEUE_LIMIT: usize = 8192;

/// The limit of the first queue after the framebuffer was finished (read, cleared, shown):
/// small, so that the background drawer starts early in a frame instead of idling while a
/// full queue fills; each queue after it may hold twice as many, up to [`QUEUE_LIMIT`].
const FIRST_QUEUE_LIMIT: usize = 1024;

/// States kept before the queue is drawn to free them.
const STATE_LIMIT: usize = 256;

/// The fragment operations and shader that queued primitives refer to.
pub struct RasterState {
    pub ops: FragmentOps,
    pub varying_count: usize,
    pub program: Arc<dyn ShaderProgram>,
}

/// A registered [`RasterState`]; valid until the queue's states are next freed (see
/// [`Deferred::is_valid`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateId {
    index: u32,
    generation: u64,
}

/// What a queued primitive is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Triangle,
    Line,
    Point,
}

impl Kind {
    fn vertices(self) -> usize {
        match self {
            Kind::Triangle => 3,
            Kind::Line => 2,
            Kind::Point => 1,
        }
    }
}

/// A queued primitive. Its vertices are in [`VertexFloats`] from `first_float`, each as x, y,
/// z, 1/w and the state's varyings (only those: the rasterizer reads no others).
#[derive(Clone, Copy, Debug)]
struct Command {
    kind: Kind,
    shading: Shading,
    state: u32,
    /// Line width or point size.
    size: f32,
    first_float: u32,
}

/// The bands (of the `bands` of a framebuffer `height` rows high) that a primitive whose
/// vertices' y run from `lo` to `hi` may touch; an empty range when it lies wholly above or
/// below the framebuffer, all bands when they are not finite.
///
/// A triangle covers row j only if the row's centre j + 0.5 lies between its lowest and highest
/// vertex; the slack (a quarter pixel, more for coordinates so large that the rasterizer's flip
/// to raster space rounds) keeps rows whose centre rounds onto an edge. Lines and points reach
/// further (widths, point sizes, softpipe's half-pixel shifts): `margin` plus two rows.
///
/// Called for every queued primitive on the context's thread, so it is plain comparisons.
fn bands_touched(lo: f32, hi: f32, kind: Kind, margin: f32, height: f32, bands: usize) -> Range<usize> {
    if !(lo.is_finite() && hi.is_finite()) {
        return 0..bands;
    }
    let (lo, hi) = if kind == Kind::Triangle {
        // The largest magnitude, max(|lo|, |hi|), as lo <= hi.
        let reach = if hi > -lo { hi } else { -lo };
        let slack = 0.25 + reach * (1.0 / 1_048_576.0);
        (lo - 0.5 - slack, hi - 0.5 + slack)
    } else {
        (lo - margin - 2.0, hi + margin + 2.0)
    };
    if hi < 0.0 || lo > height {
        return 0..0;
    }
    // Clamped to the rows there are, so that the casts are exact (and truncation a floor).
    let last_row = height - 1.0;
    let band = |y: f32| {
        let row = if y < 0.0 { 0.0 } else if y > last_row { last_row } else { y };
        row as i32 as usize / BAND_ROWS
    };
    band(lo).min(bands)..(band(hi) + 1).min(bands)
}

/// The box of a triangle: [`WindowBounds::of`] on copies of its positions alone (which is
/// all it reads, so that only they are loaded).
#[inline(always)]
fn window_bounds(v: [&RasterVertex; 3]) -> WindowBounds {
    WindowBounds::of(&v.map(|p| RasterVertex { x: p.x, y: p.y, ..RasterVertex::default() }))
}

/// The lowest and highest y of `v`, or NaN for both when one is NaN.
fn y_range<const N: usize>(v: [&RasterVertex; N]) -> (f32, f32) {
    if v.iter().any(|p| p.y.is_nan()) {
        return (f32::NAN, f32::NAN);
    }
    let (mut lo, mut hi) = (v[0].y, v[0].y);
    for p in &v[1..] {
        lo = if p.y < lo { p.y } else { lo };
        hi = if p.y > hi { p.y } else { hi };
    }
    (lo, hi)
}

/// Floats in a whole vertex: x, y, z, 1/w and every varying.
const VERTEX_FLOATS: usize = 4 + MAX_VARYINGS;

/// Varyings of an RGBA colour.
const COLOR_VARYINGS: usize = 4;

/// The queued vertices (see [`Command`]), each as x, y, z, 1/w and its state's varyings.
///
/// Written for every queued primitive on the context's thread, so each vertex is copied whole
/// (a fixed size: a few vector moves, where a copy of `count` floats is a loop) into room kept
/// past the end, and the next vertex starts right after the floats that matter, over the
/// unused tail. Only the first `used` floats are queued vertices.
#[derive(Default)]
struct VertexFloats {
    floats: Vec<f32>,
    used: usize,
}

impl VertexFloats {
    /// Appends the vertices with their first `count` varyings; returns where they start.
    #[inline(always)]
    fn push<const N: usize>(&mut self, v: [&RasterVertex; N], count: usize) -> usize {
        let start = self.used;
        let room = start + N * VERTEX_FLOATS;
        if self.floats.len() < room {
            self.grow(room);
        }
        let count = count.min(MAX_VARYINGS);
        let stride = 4 + count;
        // One bounds check for the room of all N whole vertices.
        let Some(dest) = self.floats.get_mut(start..room) else { return start };
        if count == COLOR_VARYINGS {
            // Most states interpolate a colour and no more: a fixed stride, so that every
            // vertex's place is a constant offset into `dest`.
            for (k, vertex) in v.iter().enumerate() {
                let at = k * (4 + COLOR_VARYINGS);
                dest[at..at + 4].copy_from_slice(&[vertex.x, vertex.y, vertex.z, vertex.inv_w]);
                dest[at + 4..at + 4 + COLOR_VARYINGS].copy_from_slice(&vertex.varyings[..COLOR_VARYINGS]);
            }
        } else {
            for (k, vertex) in v.iter().enumerate() {
                let at = k * stride;
                let whole = &mut dest[at..at + VERTEX_FLOATS];
                whole[..4].copy_from_slice(&[vertex.x, vertex.y, vertex.z, vertex.inv_w]);
                if count <= COLOR_VARYINGS {
                    whole[4..4 + COLOR_VARYINGS].copy_from_slice(&vertex.varyings[..COLOR_VARYINGS]);
                } else {
                    whole[4..].copy_from_slice(&vertex.varyings);
                }
            }
        }
        self.used = start + N * stride;
        start
    }

    /// Makes room for at least `room` floats (doubling, so that it is rare).
    #[cold]
    #[inline(never)]
    fn grow(&mut self, room: usize) {
        self.floats.resize(room.max(2 * self.floats.len()), 0.0);
    }

    fn queued(&self) -> &[f32] {
        &self.floats[..self.used]
    }

    fn clear(&mut self) {
        self.used = 0;
    }
}

/// A fragment shader behind a trait object, called once per run of primitives and band (not
/// per fragment), so the fragment loops stay specialised to the concrete shader.
pub trait ShaderProgram: Send + Sync {
    fn draw(&self, job: BandJob);
}

impl<S: FragmentShader + Send + Sync> ShaderProgram for S {
    fn draw(&self, job: BandJob) {
        job.run(self);
    }
}

/// Queued primitives that share a state, in submission order, to draw into one band. A band's
/// bin is drawn in such runs so that what only depends on the band and the state (the dynamic
/// call to the shader, the clip rectangle, the drawing set-up) is paid once per run, not once
/// per primitive.
pub struct BandJob<'a, 'b> {
    /// Indices into `commands`.
    run: &'b [u32],
    commands: &'b [Command],
    floats: &'b [f32],
    state: &'b RasterState,
    target: PixelTarget<'a>,
    /// The band cut by the state's scissor box, in raster space; not empty.
    clip: RasterClip,
}

impl BandJob<'_, '_> {
    fn run<S: FragmentShader>(self, shader: &S) {
        let s = self.state;
        let stride = 4 + s.varying_count.min(MAX_VARYINGS);
        let height = self.target.height as f32;
        let mut into = DrawInto::new(self.target, &s.ops, shader, self.clip, s.varying_count);
        for &c in self.run {
            let command = &self.commands[c as usize];
            let first = command.first_float as usize;
            let Some(floats) = self.floats.get(first..first + command.kind.vertices() * stride) else { continue };
            // Straight from the queue into raster space (y down), as `to_raster` does.
            let point = |k: usize| {
                let f = &floats[k * stride..(k + 1) * stride];
                RasterPoint { x: f[0], y: height - f[1], z: f[2], w: f[3], varyings: &f[4..] }
            };
            let (shading, size) = (command.shading, command.size);
            match command.kind {
                Kind::Triangle => into.raster_triangle(&[point(0), point(1), point(2)], shading),
                Kind::Line => into.raster_line(&[point(0), point(1)], size, shading),
                Kind::Point => into.raster_point(&point(0), size, shading),
            }
        }
    }
}

/// The threads that draw a queue: GLINT_THREADS, or as many as the machine has cores.
fn default_threads() -> usize {
    static THREADS: OnceLock<usize> = OnceLock::new();
    *THREADS.get_or_init(|| {
        let env = std::env::var("GLINT_THREADS").ok().and_then(|v| v.trim().parse::<usize>().ok()).filter(|&n| n > 0);
        env.unwrap_or_else(|| std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)).min(64)
    })
}

/// The primitives of one queue: moved as a whole to the thread that draws them.
#[derive(Default)]
struct Batch {
    commands: Vec<Command>,
    vertices: VertexFloats,
    /// Per band, the indices of the commands that may touch it, in submission order.
    bins: Vec<Vec<u32>>,
}

impl Batch {
    fn new(height: usize) -> Self {
        Batch { bins: (0..height.div_ceil(BAND_ROWS)).map(|_| Vec::new()).collect(), ..Batch::default() }
    }

    fn clear(&mut self) {
        self.commands.clear();
        self.vertices.clear();
        for bin in &mut self.bins {
            bin.clear();
        }
    }

    /// Draws the batch into a framebuffer of `width` x `height` on `threads` threads (the
    /// calling one included).
    fn draw(&self, states: &[Arc<RasterState>], pixels: PixelsMut, width: usize, height: usize, threads: usize) {
        if self.commands.is_empty() || width == 0 {
            return;
        }
        let band_len = BAND_ROWS * width;
        let threads = threads.min(self.bins.len()).max(1);
        let mut work: Vec<Vec<Band>> = (0..threads).map(|_| Vec::new()).collect();
        let PixelsMut { color, depth, stencil } = pixels;
        let bands = color.chunks_mut(band_len).zip(depth.chunks_mut(band_len)).zip(stencil.chunks_mut(band_len));
        for (i, ((color, depth), stencil)) in bands.enumerate() {
            if !self.bins[i].is_empty() {
                work[i % threads].push(Band { index: i, color, depth, stencil });
            }
        }
        let queue = Queue { commands: &self.commands, floats: self.vertices.queued(), states, bins: &self.bins, width, height };
        let mut work = work.into_iter();
        let mine = work.next().unwrap_or_default();
        std::thread::scope(|scope| {
            for bands in work.filter(|b| !b.is_empty()) {
                scope.spawn(move || bands.into_iter().for_each(|band| queue.draw_band(band)));
            }
            mine.into_iter().for_each(|band| queue.draw_band(band));
        });
    }
}

/// A framebuffer's pixel arrays, borrowed for drawing.
pub struct PixelsMut<'a> {
    pub color: &'a mut [[u8; 4]],
    pub depth: &'a mut [u32],
    pub stencil: &'a mut [u8],
}

/// A framebuffer's pixel arrays, owned by the background drawer while it draws into them.
pub struct Pixels {
    pub color: Vec<[u8; 4]>,
    pub depth: Vec<u32>,
    pub stencil: Vec<u8>,
}

/// A full queue being drawn in the background. Its bands are claimed one at a time (an
/// atomic counter hands each band to exactly one thread) by the drawer's threads and, once it
/// wants the pixels back, by the context's thread too.
struct Job {
    batch: Batch,
    states: Vec<Arc<RasterState>>,
    /// The arrays the pointers below point into; not touched while the job is shared.
    pixels: Pixels,
    color: *mut [u8; 4],
    depth: *mut u32,
    stencil: *mut u8,
    /// Pixels in each of the arrays.
    len: usize,
    width: usize,
    height: usize,
    /// The drawer's threads, its own included.
    threads: usize,
    next_band: AtomicUsize,
}

// SAFETY: the raw pointers point into `pixels`, which the job owns and nobody else uses while
// it is shared; every band (a disjoint range of them) is written by the one thread that
// claimed it (see `Job::draw_claimed_bands`).
unsafe impl Send for Job {}
unsafe impl Sync for Job {}

impl Job {
    fn new(batch: Batch, states: Vec<Arc<RasterState>>, mut pixels: Pixels, width: usize, height: usize, threads: usize) -> Self {
        let (color, depth, stencil) = (pixels.color.as_mut_ptr(), pixels.depth.as_mut_ptr(), pixels.stencil.as_mut_ptr());
        let len = (width * height).min(pixels.color.len()).min(pixels.depth.len()).min(pixels.stencil.len());
        Job { batch, states, pixels, color, depth, stencil, len, width, height, threads, next_band: AtomicUsize::new(0) }
    }

    /// Claims bands not yet claimed and draws them, until none is left.
    fn draw_claimed_bands(&self) {
        let band_len = BAND_ROWS * self.width;
        let queue = Queue { commands: &self.batch.commands, floats: self.batch.vertices.queued(), states: &self.states, bins: &self.batch.bins, width: self.width, height: self.height };
        loop {
            let index = self.next_band.fetch_add(1, Ordering::Relaxed);
            if index >= self.batch.bins.len() {
                break;
            }
            let start = index * band_len;
            if self.batch.bins[index].is_empty() || start >= self.len {
                continue;
            }
            let count = band_len.min(self.len - start);
            // SAFETY: `index` is claimed by this thread alone, so the pixels [start, start +
            // count) of each array (inside it: `start + count <= len`) are borrowed
            // by no one else until the job is collected, after every thread is done.
            let band = unsafe {
                Band {
                    index,
                    color: std::slice::from_raw_parts_mut(self.color.add(start), count),
                    depth: std::slice::from_raw_parts_mut(self.depth.add(start), count),
                    stencil: std::slice::from_raw_parts_mut(self.stencil.add(start), count),
                }
            };
            queue.draw_band(band);
        }
    }

    /// Draws on the drawer's threads (the calling one and `threads - 1` helpers).
    fn draw_on_drawer(&self) {
        std::thread::scope(|scope| {
            for _ in 1..self.threads {
                scope.spawn(|| self.draw_claimed_bands());
            }
            self.draw_claimed_bands();
        });
    }
}

/// A thread that draws full queues while the context goes on queueing the next one. It ends
/// when its framebuffer drops it.
struct BackgroundDrawer {
    jobs: Sender<Arc<Job>>,
    /// One message per job, once the drawer's threads are done with it (and have let it go).
    done: Receiver<()>,
}

impl BackgroundDrawer {
    fn start() -> Option<Self> {
        let (jobs, job_inbox) = channel::<Arc<Job>>();
        let (done_outbox, done) = channel::<()>();
        let run = move || {
            for job in job_inbox {
                job.draw_on_drawer();
                drop(job);
                if done_outbox.send(()).is_err() {
                    break;
                }
            }
        };
        std::thread::Builder::new().name("glint-raster".into()).spawn(run).ok()?;
        Some(BackgroundDrawer { jobs, done })
    }
}

/// The queue of a framebuffer.
pub struct Deferred {
    batch: Batch,
    /// A drawn batch kept to be refilled (its vectors keep their capacity).
    spare: Option<Batch>,
    states: Vec<Arc<RasterState>>,
    generation: u64,
    /// The framebuffer's height, converted once for [`bands_touched`].
    height: f32,
    threads: usize,
    drawer: Option<BackgroundDrawer>,
    /// The job being drawn in the background (it holds the framebuffer's pixels).
    in_flight: Option<Arc<Job>>,
    /// When the queue counts as full (see [`FIRST_QUEUE_LIMIT`]).
    limit: usize,
}

impl Deferred {
    pub fn new(height: usize) -> Self {
        let batch = Batch::new(height);
        Deferred { batch, spare: None, states: Vec::new(), generation: 0, height: height as f32, threads: default_threads(), drawer: None, in_flight: None, limit: FIRST_QUEUE_LIMIT }
    }

    pub fn set_threads(&mut self, threads: usize) {
        self.threads = threads.max(1);
    }

    pub fn threads(&self) -> usize {
        self.threads
    }

    /// Whether `id` still names a registered state.
    pub fn is_valid(&self, id: StateId) -> bool {
        id.generation == self.generation && (id.index as usize) < self.states.len()
    }

    /// Whether registering another state would free the existing ones (draw the queue first).
    pub fn states_full(&self) -> bool {
        self.states.len() >= STATE_LIMIT
    }

    pub fn register(&mut self, state: RasterState) -> StateId {
        self.states.push(Arc::new(state));
        StateId { index: self.states.len() as u32 - 1, generation: self.generation }
    }

    pub fn is_full(&self) -> bool {
        self.batch.commands.len() >= self.limit
    }

    /// Queues a primitive that may touch `bands`.
    #[inline(always)]
    fn push<const N: usize>(&mut self, kind: Kind, v: [&RasterVertex; N], size: f32, shading: Shading, state: StateId, bands: Range<usize>) {
        if bands.is_empty() {
            return;
        }
        let batch = &mut self.batch;
        let Some(registered) = self.states.get(state.index as usize) else { return };
        let index = batch.commands.len() as u32;
        for bin in &mut batch.bins[bands] {
            bin.push(index);
        }
        let first_float = batch.vertices.push(v, registered.varying_count) as u32;
        batch.commands.push(Command { kind, shading, state: state.index, size, first_float });
    }

    /// Queues a line or a point.
    fn push_reaching<const N: usize>(&mut self, kind: Kind, v: [&RasterVertex; N], size: f32, shading: Shading, state: StateId) {
        let (lo, hi) = y_range(v);
        let bands = bands_touched(lo, hi, kind, size.abs() * 0.5, self.height, self.batch.bins.len());
        self.push(kind, v, size, shading, state, bands);
    }

    /// Queues a triangle, unless it certainly covers no pixel centre (as many triangles
    /// smaller than a pixel do: 15% of the bench's `fine` scene), so that it is dropped here
    /// rather than queued and set up in a band job. (A NaN y that the box skipped bins the
    /// triangle by its other vertices: it draws nothing anyway.)
    pub fn triangle(&mut self, v: [&RasterVertex; 3], shading: Shading, state: StateId) {
        let b = window_bounds(v);
        if misses_every_pixel_centre(&b, self.height) {
            return;
        }
        let bands = bands_touched(b.y_lo, b.y_hi, Kind::Triangle, 0.0, self.height, self.batch.bins.len());
        self.push(Kind::Triangle, v, 0.0, shading, state, bands);
    }

    pub fn line(&mut self, v: &[RasterVertex; 2], width: f32, shading: Shading, state: StateId) {
        self.push_reaching(Kind::Line, v.each_ref(), width, shading, state);
    }

    pub fn point(&mut self, v: &RasterVertex, size: f32, shading: Shading, state: StateId) {
        self.push_reaching(Kind::Point, [v], size, shading, state);
    }

    /// Draws every queued primitive into `pixels` (a framebuffer of `width` x `height`) on the
    /// calling thread and its helpers, and empties the queue. With `free_states`, the
    /// registered states go too. Collect a background draw ([`Deferred::collect`]) first.
    pub fn draw(&mut self, pixels: PixelsMut, width: usize, height: usize, free_states: bool) {
        debug_assert!(self.in_flight.is_none(), "a background draw still holds the pixels");
        self.batch.draw(&self.states, pixels, width, height, self.threads);
        self.batch.clear();
        self.limit = FIRST_QUEUE_LIMIT;
        if free_states && !self.states.is_empty() {
            self.states.clear();
            self.generation += 1;
        }
    }

    /// Starts drawing the queue on the background drawer, which takes `pixels` until
    /// [`Deferred::collect`] gives them back, and empties the queue (the states stay). Gives
    /// `pixels` back at once, queue untouched, when there is no background drawer (one
    /// thread, or no thread could be started), so that the caller draws it itself.
    pub fn draw_in_background(&mut self, pixels: Pixels, width: usize, height: usize) -> Result<(), Pixels> {
        debug_assert!(self.in_flight.is_none(), "one background draw at a time");
        if self.threads < 2 || self.batch.commands.is_empty() {
            return Err(pixels);
        }
        if self.drawer.is_none() {
            self.drawer = BackgroundDrawer::start();
        }
        let Some(drawer) = &self.drawer else { return Err(pixels) };
        let next = self.spare.take().unwrap_or_else(|| Batch::new(height));
        let batch = std::mem::replace(&mut self.batch, next);
        let job = Arc::new(Job::new(batch, self.states.clone(), pixels, width, height, self.threads - 1));
        match drawer.jobs.send(job.clone()) {
            Ok(()) => {
                self.in_flight = Some(job);
                self.limit = (self.limit * 2).min(QUEUE_LIMIT);
                Ok(())
            }
            Err(_) => {
                // The drawer is gone: take the queue back (it is drawn by the caller).
                self.drawer = None;
                let job = Arc::try_unwrap(job).unwrap_or_else(|_| unreachable!("the job was never shared"));
                self.spare = Some(std::mem::replace(&mut self.batch, job.batch));
                Err(job.pixels)
            }
        }
    }

    /// Helps draw the queue being drawn in the background, waits for the drawer to be done
    /// with it and gives back its pixels (`None` when none is under way).
    pub fn collect(&mut self) -> Option<Pixels> {
        let job = self.in_flight.take()?;
        job.draw_claimed_bands();
        let drawer_done = self.drawer.as_ref().is_some_and(|d| d.done.recv().is_ok());
        if !drawer_done {
            // The drawer died (its threads have let the job go while unwinding).
            self.drawer = None;
        }
        let mut job = Arc::try_unwrap(job).unwrap_or_else(|_| unreachable!("the drawer let the job go before saying so"));
        job.batch.clear();
        self.spare = Some(job.batch);
        Some(job.pixels)
    }
}

/// The rows of one band, owned by the thread that draws it.
struct Band<'a> {
    index: usize,
    color: &'a mut [[u8; 4]],
    depth: &'a mut [u32],
    stencil: &'a mut [u8],
}

/// What all threads read while drawing a queue.
#[derive(Clone, Copy)]
struct Queue<'q> {
    commands: &'q [Command],
    floats: &'q [f32],
    states: &'q [Arc<RasterState>],
    bins: &'q [Vec<u32>],
    width: usize,
    height: usize,
}

impl Queue<'_> {
    /// Draws the band's bin, one run of primitives sharing a state at a time.
    fn draw_band(&self, band: Band) {
        let Band { index, color, depth, stencil } = band;
        let first_row = index * BAND_ROWS;
        let rows = color.len() / self.width;
        let rect = PixelRect { x0: 0, y0: first_row as i32, x1: self.width as i32, y1: (first_row + rows) as i32 };
        let mut rest = self.bins[index].as_slice();
        while !rest.is_empty() {
            let (run, state_index) = self.same_state_run(rest);
            rest = &rest[run.len()..];
            let Some(state) = self.states.get(state_index) else { continue };
            let clip = raster_clip(self.width, self.height, state.ops.scissor, Some(rect));
            if clip.is_empty() {
                // The scissor box leaves nothing of this band: the run draws no pixel here.
                continue;
            }
            let target = PixelTarget { color: &mut *color, depth: &mut *depth, stencil: &mut *stencil, width: self.width, height: self.height, first_row };
            state.program.draw(BandJob { run, commands: self.commands, floats: self.floats, state, target, clip });
        }
    }

    /// The leading commands of `bin` (not empty) that share the first one's state, and that
    /// state's index.
    fn same_state_run<'b>(&self, bin: &'b [u32]) -> (&'b [u32], usize) {
        let state = |c: u32| self.commands[c as usize].state;
        let first = state(bin[0]);
        let len = bin.iter().position(|&c| state(c) != first).unwrap_or(bin.len());
        (&bin[..len], first as usize)
    }
}
