//! Deferred, banded rasterization on several threads.
//!
//! A GL context does not draw its primitives when they are submitted: it queues them on the
//! framebuffer, sorted into bins of [`BAND_ROWS`] framebuffer rows by the rows they may touch.
//! When the queue is drawn (it is full, or something is about to read or resize the
//! framebuffer), every band is drawn on its own, its primitives (and clears) in submission
//! order, each clipped to the band. A pixel's value does not depend on where a clip rectangle starts (see
//! `planes.rs`), and every pixel sees the same primitives in the same order, so the result is
//! the same, bit for bit, whether the bands are drawn on one thread or on several, and the same
//! as drawing each primitive at once. Drawing band by band also keeps each band's colour and
//! depth in cache while all of the queue's primitives are drawn into it.
//!
//! A queue that fills up is drawn in the background (by a drawer thread and its helpers, and
//! by the context's thread when the drawer falls behind or the pixels are wanted back) while
//! the context queues the next one. A queue draws a band only once the queue before has
//! finished that band ([`BandProgress`]), so this too keeps every pixel's primitives in
//! submission order, while different bands of consecutive queues are drawn at the same time.

use super::clear::{Clear, ClearTarget};
use super::primitives::Scratch;
use super::fragment_loop::{PixelTarget, RasterClip};
use super::primitives::{raster_clip, DrawInto};
use super::presented::PresentedFrame;
use super::small_triangles::{certainly_draws_nothing, WindowBounds, WindowXY};
use super::triangle::RasterPoint;
use super::{copy_varyings, FragmentOps, FragmentShader, PixelRect, RasterVertex, SampleCounter, Shading, MAX_VARYINGS};
use std::ops::Range;
use std::sync::mpsc::{channel, Receiver, Sender};
use std::collections::VecDeque;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

/// Framebuffer rows per band: small enough to balance two threads on small frames, large
/// enough that a triangle rarely straddles two bands (a straddling triangle is set up once per
/// band); 32 rows gave fewer band jobs per triangle and fewer instructions than 16 on the
/// bench (docs/performance.md).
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
    /// The active occlusion query's count (with `ops.count_samples`).
    pub samples: Option<SampleCounter>,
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
    /// Triangles over shared vertices (see [`QueuedMesh`]), drawn in the order given.
    TriangleMesh,
    Line,
    Point,
    /// A clear of a rectangle (see `clear.rs`), done band by band in its turn.
    Clear,
    /// A copy of the colour buffer into a presented frame (see `presented.rs`), band by band in
    /// its turn.
    Present,
}

/// A queued primitive. Its vertices are in [`VertexFloats`] from `first_float`, each as x, y,
/// z, 1/w and the state's varyings (only those: the rasterizer reads no others). For a mesh
/// `first_float` is its index in [`Batch::meshes`]. A clear has no state
/// ([`NO_STATE`]) and `first_float` is its index in [`Batch::clears`].
#[derive(Clone, Copy, Debug)]
struct Command {
    kind: Kind,
    shading: Shading,
    state: u32,
    /// Line width or point size.
    size: f32,
    first_float: u32,
}

/// The state of commands that have none (clears).
const NO_STATE: u32 = u32::MAX;

/// One triangle of a mesh: its vertices (indices into the mesh's) and the bands it may touch
/// (see [`Deferred::triangle_bands`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MeshTriangle {
    vertices: [u8; 3],
    first_band: u16,
    end_band: u16,
}

impl MeshTriangle {
    /// The triangle over `vertices` touching `bands` (not empty; from
    /// [`Deferred::triangle_bands`] of a queue that [`Deferred::takes_meshes`], so below 2^16).
    #[inline(always)]
    pub fn new(vertices: [u8; 3], bands: &Range<usize>) -> Self {
        MeshTriangle { vertices, first_band: bands.start as u16, end_band: bands.end as u16 }
    }
}

/// The most vertices a mesh may have (its indices are bytes).
pub const MESH_VERTICES: usize = 256;

/// A queued mesh: triangles (of a strip or a list) whose vertices are queued once, however
/// many triangles share them, binned as one into the bands any of them touches. Each band
/// job draws those of its triangles that touch its band. So a triangle costs the context's
/// thread (the busier one in finely tessellated scenes) a [`MeshTriangle`] of eight bytes,
/// where alone it costs three whole vertices, a command and an entry in each of its bins.
#[derive(Clone, Copy, Debug)]
struct QueuedMesh {
    /// Where its vertices start in [`VertexFloats`].
    first_float: u32,
    vertices: u32,
    /// Its triangles in [`Batch::mesh_triangles`].
    first_triangle: u32,
    triangles: u32,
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
/// Called for every queued primitive on the context's thread, so it is plain comparisons,
/// always inlined.
#[inline(always)]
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
        let row = y.max(0.0).min(last_row);
        // SAFETY: `max` and `min` make `row` a number from -1 (no rows) to `height` (a NaN
        // becomes 0), inside i32.
        unsafe { row.to_int_unchecked::<i32>() as usize / BAND_ROWS }
    };
    band(lo).min(bands)..(band(hi) + 1).min(bands)
}

/// The window positions of a triangle's vertices, all that the tests of
/// [`certainly_draws_nothing`] read.
#[inline(always)]
fn positions(v: [&RasterVertex; 3]) -> [WindowXY; 3] {
    v.map(|p| [p.x, p.y])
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
        self.push_each(v, N, count)
    }

    /// Appends `vertices` (a mesh's) with their first `count` varyings; returns where they
    /// start.
    #[inline(always)]
    fn push_all(&mut self, vertices: &[RasterVertex], count: usize) -> usize {
        self.push_each(vertices, vertices.len(), count)
    }

    /// Appends the `n` `vertices` with their first `count` varyings; returns where they
    /// start. Always inlined: from [`Self::push`] `n` is a constant and the loop unrolls.
    #[inline(always)]
    fn push_each<'v>(&mut self, vertices: impl IntoIterator<Item = &'v RasterVertex>, n: usize, count: usize) -> usize {
        let start = self.used;
        let room = start + n * VERTEX_FLOATS;
        if self.floats.len() < room {
            self.grow(room);
        }
        let count = count.min(MAX_VARYINGS);
        let stride = 4 + count;
        // One bounds check for the room of all n whole vertices.
        let Some(dest) = self.floats.get_mut(start..room) else { return start };
        if count == COLOR_VARYINGS {
            // Most states interpolate a colour and no more: a fixed stride, so that every
            // vertex's place is a constant offset into `dest`.
            for (whole, vertex) in dest.chunks_exact_mut(4 + COLOR_VARYINGS).zip(vertices) {
                whole[..4].copy_from_slice(&[vertex.x, vertex.y, vertex.z, vertex.inv_w]);
                whole[4..].copy_from_slice(&vertex.varyings[..COLOR_VARYINGS]);
            }
        } else {
            for (k, vertex) in vertices.into_iter().take(n).enumerate() {
                let at = k * stride;
                let whole = &mut dest[at..at + VERTEX_FLOATS];
                whole[..4].copy_from_slice(&[vertex.x, vertex.y, vertex.z, vertex.inv_w]);
                // A fixed-size copy made inline (a slice copy of `count` floats calls memcpy
                // for every vertex).
                let varyings: &mut [f32; MAX_VARYINGS] = (&mut whole[4..]).try_into().expect("a whole vertex");
                copy_varyings(varyings, &vertex.varyings, count);
            }
        }
        self.used = start + n * stride;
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
    /// Indices into `queued.commands`.
    run: &'b [u32],
    queued: QueuedPrimitives<'b>,
    state: &'b RasterState,
    target: PixelTarget<'a>,
    /// The band cut by the state's scissor box, in raster space; not empty.
    clip: RasterClip,
    /// The band's index.
    band: usize,
    /// The drawing thread's working storage, empty between runs.
    scratch: &'b mut Scratch,
}

/// The queue's primitives, as a band job reads them.
#[derive(Clone, Copy)]
struct QueuedPrimitives<'q> {
    commands: &'q [Command],
    floats: &'q [f32],
    meshes: &'q [QueuedMesh],
    mesh_triangles: &'q [MeshTriangle],
}

impl BandJob<'_, '_> {
    fn run<S: FragmentShader>(self, shader: &S) {
        if super::fragment_loop::has_avx2() {
            // SAFETY: the CPU has AVX2.
            unsafe { self.run_avx2(shader) }
        } else {
            self.run_primitives::<S, false>(shader)
        }
    }

    /// [`BandJob::run_primitives`] compiled for AVX2: the set-up's SSE2 code in three-operand
    /// form, without the register copies that two-operand SSE needs (a few percent of the
    /// bench's instructions, docs/performance.md). The span loops stay calls of their own
    /// (inlined here, the walk over a small triangle's spans compiles to far worse code). Same operations, same bits: AVX2
    /// brings no fused multiply-add, and Rust never contracts a multiply and an add.
    #[inline(never)]
    #[cfg_attr(target_arch = "x86_64", target_feature(enable = "avx2"))]
    unsafe fn run_avx2<S: FragmentShader>(self, shader: &S) {
        self.run_primitives::<S, true>(shader)
    }

    /// The run's primitives drawn in turn; `AVX2` (set where the CPU has it) lets the
    /// triangle set-up round with SSE4.1's instruction and work out a small triangle's spans
    /// in AVX2.
    #[inline(always)]
    fn run_primitives<S: FragmentShader, const AVX2: bool>(self, shader: &S) {
        let s = self.state;
        let stride = 4 + s.varying_count.min(MAX_VARYINGS);
        let height = self.target.height as f32;
        if self.clip.is_empty() {
            return; // never, as built; `raster_triangle` relies on it
        }
        let mut into = DrawInto::counting(self.target, &s.ops, s.samples.as_ref(), shader, self.clip, s.varying_count, self.scratch);
        let queued = self.queued;
        for &c in self.run {
            let command = &queued.commands[c as usize];
            let first = command.first_float as usize;
            // The command's `n` vertices, or none when the queue does not hold them.
            let vertices = |n: usize| queued.floats.get(first..first + n * stride);
            let point = |f, k| queued_point(f, k, stride, height);
            let (shading, size) = (command.shading, command.size);
            // One dispatch on the kind, which also says how many vertices to read.
            match command.kind {
                Kind::Triangle => {
                    let Some(f) = vertices(3) else { continue };
                    into.raster_triangle::<AVX2>(&[point(f, 0), point(f, 1), point(f, 2)], shading);
                }
                Kind::TriangleMesh => {
                    let Some(mesh) = queued.mesh(first, stride) else { continue };
                    // Only flat shading takes vertex 0's varyings from elsewhere.
                    match shading {
                        Shading::Flat => mesh.draw::<S, AVX2, true>(&mut into, self.band, height),
                        Shading::Smooth => mesh.draw::<S, AVX2, false>(&mut into, self.band, height),
                    }
                }
                Kind::Line => {
                    let Some(f) = vertices(2) else { continue };
                    into.raster_line(&[point(f, 0), point(f, 1)], size, shading);
                }
                Kind::Point => {
                    let Some(f) = vertices(1) else { continue };
                    into.raster_point(&point(f, 0), size, shading);
                }
                Kind::Clear | Kind::Present => {} // never in a run: see Queue::draw_band
            }
        }
    }
}

impl<'q> QueuedPrimitives<'q> {
    /// Mesh `index`, its vertices `stride` floats each; `None` when the queue does not hold it.
    #[inline(always)]
    fn mesh(&self, index: usize, stride: usize) -> Option<MeshInQueue<'q>> {
        let mesh = self.meshes.get(index)?;
        let first_float = mesh.first_float as usize;
        let floats = self.floats.get(first_float..first_float + mesh.vertices as usize * stride)?;
        let first_triangle = mesh.first_triangle as usize;
        let triangles = self.mesh_triangles.get(first_triangle..first_triangle + mesh.triangles as usize)?;
        Some(MeshInQueue { floats, vertices: mesh.vertices as usize, stride, triangles })
    }
}

/// A queued mesh, as a band job reads it.
struct MeshInQueue<'q> {
    /// Its `vertices` vertices, `stride` floats each (4 or more).
    floats: &'q [f32],
    vertices: usize,
    stride: usize,
    triangles: &'q [MeshTriangle],
}

impl MeshInQueue<'_> {
    /// Draws into `into` (band `band` of a framebuffer `height` rows high) the mesh's
    /// triangles that may touch the band; when `FLAT`, each with its last vertex's varyings
    /// (see [`Deferred::triangle_mesh`]).
    #[inline(always)]
    fn draw<S: FragmentShader, const AVX2: bool, const FLAT: bool>(&self, into: &mut DrawInto<S>, band: usize, height: f32) {
        let shading = if FLAT { Shading::Flat } else { Shading::Smooth };
        for t in self.triangles {
            let Some(v) = self.touching(t, band) else { continue };
            let mut points = v.map(|k| self.point(k, height));
            if FLAT {
                // Flat shading reads vertex 0's varyings alone (see `Shading::Flat`).
                points[0].varyings = points[2].varyings;
            }
            into.raster_triangle::<AVX2>(&points, shading);
        }
    }

    /// The vertices of triangle `t` when it may touch `band` (and names only vertices the
    /// mesh has), checked once here so that they are read unchecked.
    #[inline(always)]
    fn touching(&self, t: &MeshTriangle, band: usize) -> Option<[MeshVertex; 3]> {
        let v = t.vertices.map(usize::from);
        let touches = (t.first_band as usize) <= band && band < t.end_band as usize;
        (touches && v[0].max(v[1]).max(v[2]) < self.vertices).then_some(v.map(MeshVertex))
    }

    /// Vertex `k` in raster space, as [`queued_point`] makes it (a `MeshVertex` comes from
    /// `touching`).
    #[inline(always)]
    fn point(&self, k: MeshVertex, height: f32) -> RasterPoint<'_> {
        let at = k.0 * self.stride;
        // SAFETY: a `MeshVertex` is below `vertices` (see `touching`), so its floats are in
        // `floats`.
        let f = unsafe { self.floats.get_unchecked(at..at + self.stride) };
        RasterPoint { x: f[0], y: height - f[1], z: f[2], w: f[3], varyings: &f[4..] }
    }
}

/// A vertex of a [`MeshInQueue`], checked to be one of its vertices.
#[derive(Clone, Copy)]
struct MeshVertex(usize);

/// Vertex `k` of the queued vertices `f` (each `stride` floats), straight from the queue into
/// raster space (y down, `height` rows), as `to_raster` does.
#[inline(always)]
fn queued_point(f: &[f32], k: usize, stride: usize, height: f32) -> RasterPoint<'_> {
    let f = &f[k * stride..(k + 1) * stride];
    RasterPoint { x: f[0], y: height - f[1], z: f[2], w: f[3], varyings: &f[4..] }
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
    meshes: Vec<QueuedMesh>,
    /// The triangles of every mesh, mesh after mesh.
    mesh_triangles: Vec<MeshTriangle>,
    /// The queued clears and their rectangles (framebuffer rows and columns).
    clears: Vec<(Clear, PixelRect)>,
    /// The frames the queued presents copy into.
    presents: Vec<Arc<PresentedFrame>>,
}

impl Batch {
    fn new(height: usize) -> Self {
        Batch { bins: (0..height.div_ceil(BAND_ROWS)).map(|_| Vec::new()).collect(), ..Batch::default() }
    }

    fn clear(&mut self) {
        self.commands.clear();
        self.vertices.clear();
        self.meshes.clear();
        self.mesh_triangles.clear();
        self.clears.clear();
        self.presents.clear();
        for bin in &mut self.bins {
            bin.clear();
        }
    }

    /// What the threads drawing the batch read.
    fn queue<'q>(&'q self, states: &'q [Arc<RasterState>], width: usize, height: usize) -> Queue<'q> {
        let queued = QueuedPrimitives { commands: &self.commands, floats: self.vertices.queued(), meshes: &self.meshes, mesh_triangles: &self.mesh_triangles };
        Queue { queued, clears: &self.clears, presents: &self.presents, states, bins: &self.bins, width, height }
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
        let queue = self.queue(states, width, height);
        let mut work = work.into_iter();
        let mine = work.next().unwrap_or_default();
        std::thread::scope(|scope| {
            for bands in work.filter(|b| !b.is_empty()) {
                scope.spawn(move || {
                    let mut scratch = Scratch::new();
                    bands.into_iter().for_each(|band| queue.draw_band(band, &mut scratch))
                });
            }
            let mut scratch = Scratch::new();
            mine.into_iter().for_each(|band| queue.draw_band(band, &mut scratch));
        });
    }
}

/// A framebuffer's pixel arrays, borrowed for drawing.
pub struct PixelsMut<'a> {
    pub color: &'a mut [[u8; 4]],
    pub depth: &'a mut [u32],
    pub stencil: &'a mut [u8],
}

/// A framebuffer's pixel arrays, lent to the background drawer while queues are drawn into them.
pub struct Pixels {
    pub color: Vec<[u8; 4]>,
    pub depth: Vec<u32>,
    pub stencil: Vec<u8>,
}

/// Lent pixels, shared by the jobs that draw into them. The arrays are not touched through
/// `pixels` while they are shared: jobs write through the pointers, each band by the one
/// thread that claimed it (see [`Job::draw_claimed_bands`]).
struct LentPixels {
    pixels: Pixels,
    color: *mut [u8; 4],
    depth: *mut u32,
    stencil: *mut u8,
    /// Pixels in each of the arrays.
    len: usize,
}

// SAFETY: see the comment on the struct; the pointers point into `pixels`, which moves with it
// (a Vec's buffer does not move when the Vec does).
unsafe impl Send for LentPixels {}
unsafe impl Sync for LentPixels {}

impl LentPixels {
    fn new(mut pixels: Pixels, width: usize, height: usize) -> Self {
        let (color, depth, stencil) = (pixels.color.as_mut_ptr(), pixels.depth.as_mut_ptr(), pixels.stencil.as_mut_ptr());
        let len = (width * height).min(pixels.color.len()).min(pixels.depth.len()).min(pixels.stencil.len());
        LentPixels { pixels, color, depth, stencil, len }
    }

    /// The arrays back, once no job shares them (a copy if one still does, which only a
    /// drawer that died with jobs unread can leave behind).
    fn give_back(lent: Arc<LentPixels>) -> Pixels {
        match Arc::try_unwrap(lent) {
            Ok(lent) => lent.pixels,
            Err(shared) => {
                let p = &shared.pixels;
                Pixels { color: p.color.clone(), depth: p.depth.clone(), stencil: p.stencil.clone() }
            }
        }
    }
}

/// How far each band has been drawn: the number of the last job that finished it (jobs are
/// numbered 1, 2, ... as they are handed out). Job n draws a band only once job n - 1 has
/// finished it, so every band still sees the queues in submission order, while the drawer can
/// start on the next job's bands before the context's thread has finished its last band of
/// the one before (and the context need not wait for the drawer's last band to queue on).
struct BandProgress {
    drawn: Vec<AtomicU64>,
}

impl BandProgress {
    fn new(bands: usize) -> Self {
        BandProgress { drawn: (0..bands).map(|_| AtomicU64::new(0)).collect() }
    }

    /// Waits until job `job` has finished band `band` (a band or so of drawing at most: the
    /// job claimed it before, on a thread that is drawing it).
    fn wait_for(&self, band: usize, job: u64) {
        let mut spins = 0u32;
        while self.drawn[band].load(Ordering::Acquire) < job {
            if spins < 100 {
                spins += 1;
                std::hint::spin_loop();
            } else {
                std::thread::yield_now();
            }
        }
    }
}

/// Marks a band finished by a job when dropped: also when drawing it unwinds, so that the next
/// job's wait for the band ends.
struct BandFinished<'a> {
    progress: &'a BandProgress,
    band: usize,
    job: u64,
}

impl Drop for BandFinished<'_> {
    fn drop(&mut self) {
        self.progress.drawn[self.band].store(self.job, Ordering::Release);
    }
}

/// A full queue drawn in the background. Its bands are claimed one at a time (an atomic
/// counter hands each band to exactly one thread) by the drawer's threads and, when the drawer
/// falls behind or the pixels are wanted back, by the context's thread too.
struct Job {
    batch: Batch,
    states: Vec<Arc<RasterState>>,
    pixels: Arc<LentPixels>,
    progress: Arc<BandProgress>,
    /// This job's number (see [`BandProgress`]).
    number: u64,
    width: usize,
    height: usize,
    /// The drawer's threads, its own included.
    threads: usize,
    next_band: AtomicUsize,
}

impl Job {
    /// Claims bands not yet claimed and draws each once the job before has finished it, until
    /// none is left. Every band is marked finished, those with nothing to draw too.
    fn draw_claimed_bands(&self) {
        let band_len = BAND_ROWS * self.width;
        let lent = &*self.pixels;
        let batch = &self.batch;
        let queue = batch.queue(&self.states, self.width, self.height);
        // Made at the first band with something to draw (this thread may find none left).
        let mut scratch = None;
        loop {
            let index = self.next_band.fetch_add(1, Ordering::Relaxed);
            if index >= self.batch.bins.len() {
                break;
            }
            // Before an empty band is marked too: the next job must not start on it while the
            // one before still draws it.
            self.progress.wait_for(index, self.number - 1);
            let _finished = BandFinished { progress: &self.progress, band: index, job: self.number };
            let start = index * band_len;
            if self.batch.bins[index].is_empty() || start >= lent.len {
                continue;
            }
            let count = band_len.min(lent.len - start);
            // SAFETY: `index` is claimed by this thread alone, and the jobs before have
            // finished it, so the pixels [start, start + count) of each array (inside it:
            // `start + count <= len`) are borrowed by no one else until the band is marked.
            let band = unsafe {
                Band {
                    index,
                    color: std::slice::from_raw_parts_mut(lent.color.add(start), count),
                    depth: std::slice::from_raw_parts_mut(lent.depth.add(start), count),
                    stencil: std::slice::from_raw_parts_mut(lent.stencil.add(start), count),
                }
            };
            queue.draw_band(band, scratch.get_or_insert_with(Scratch::new));
        }
    }

    fn all_claimed(&self) -> bool {
        self.next_band.load(Ordering::Relaxed) >= self.batch.bins.len()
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

/// A thread that draws full queues, in order, while the context goes on queueing. It ends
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

/// Jobs in flight at most (each holds a full queue).
const MAX_IN_FLIGHT: usize = 3;

/// Jobs in flight from which the context's thread helps draw before it queues on: with one
/// the drawer is busy, with two it has a full queue waiting and has fallen behind.
const HELP_DEPTH: usize = 2;

/// The queue of a framebuffer.
pub struct Deferred {
    batch: Batch,
    /// Drawn batches kept to be refilled (their vectors keep their capacity).
    spares: Vec<Batch>,
    states: Vec<Arc<RasterState>>,
    generation: u64,
    /// The framebuffer's height, converted once for [`bands_touched`].
    height: f32,
    threads: usize,
    drawer: Option<BackgroundDrawer>,
    /// The jobs handed to the drawer and not yet collected, oldest first.
    in_flight: VecDeque<Arc<Job>>,
    /// The framebuffer's pixels, while jobs draw into them.
    lent: Option<Arc<LentPixels>>,
    progress: Arc<BandProgress>,
    /// The number of the last job handed out.
    jobs: u64,
    /// The number of the job that holds the last frame presented (see [`Deferred::end_frame`]).
    frame_end: u64,
    /// When the queue counts as full (see [`FIRST_QUEUE_LIMIT`]).
    limit: usize,
}

impl Deferred {
    pub fn new(height: usize) -> Self {
        let batch = Batch::new(height);
        let progress = Arc::new(BandProgress::new(batch.bins.len()));
        Deferred {
            batch,
            spares: Vec::new(),
            states: Vec::new(),
            generation: 0,
            height: height as f32,
            threads: default_threads(),
            drawer: None,
            in_flight: VecDeque::new(),
            lent: None,
            progress,
            jobs: 0,
            frame_end: 0,
            limit: FIRST_QUEUE_LIMIT,
        }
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

    /// Whether the queue holds [`QUEUE_LIMIT`] (or the current limit) primitives, a mesh's
    /// triangles counting one each.
    pub fn is_full(&self) -> bool {
        self.batch.commands.len() + self.batch.mesh_triangles.len() >= self.limit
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

    /// Queues a triangle, unless it certainly draws nothing (as many triangles smaller than a
    /// pixel do: a third of those the bench's `fine` scene hands here), so that it is dropped here
    /// rather than queued and set up in a band job. (A NaN y that the box skipped bins the
    /// triangle by its other vertices: it draws nothing anyway.) Always inlined into
    /// [`super::Framebuffer::queue_triangle`]: left to itself, the compiler inlines it or not
    /// as unrelated code changes, and the call costs more than the test it guards.
    #[inline(always)]
    pub fn triangle(&mut self, v: [&RasterVertex; 3], shading: Shading, state: StateId) {
        let bands = self.triangle_bands(v);
        self.push(Kind::Triangle, v, 0.0, shading, state, bands);
    }

    /// The bands the triangle `v` (window coordinates) may touch: none when it certainly
    /// draws nothing. Always inlined, as [`Deferred::triangle`] is.
    #[inline(always)]
    pub fn triangle_bands(&self, v: [&RasterVertex; 3]) -> Range<usize> {
        let p = positions(v);
        let b = WindowBounds::of(&p);
        if certainly_draws_nothing(&p, &b, self.height) {
            return 0..0;
        }
        bands_touched(b.y_lo, b.y_hi, Kind::Triangle, 0.0, self.height, self.batch.bins.len())
    }

    /// Whether meshes may be queued: whether every band's index fits a [`MeshTriangle`] (a
    /// framebuffer under 2^21 rows high).
    pub fn takes_meshes(&self) -> bool {
        self.batch.bins.len() <= usize::from(u16::MAX)
    }

    /// Queues a mesh: the `triangles` over `vertices` (at most [`MESH_VERTICES`]), each
    /// with the bands [`Deferred::triangle_bands`] gave it (not empty), `bands` all of them;
    /// drawn in order as [`Deferred::triangle`] draws each, except that under
    /// [`Shading::Flat`] each takes the varyings of its last vertex (GL's provoking vertex in
    /// every strip and list of triangles or quads), not its first. Triangles naming a vertex
    /// past the end are skipped.
    pub fn triangle_mesh(&mut self, vertices: &[RasterVertex], triangles: &[MeshTriangle], bands: Range<usize>, shading: Shading, state: StateId) {
        if vertices.len() > MESH_VERTICES || triangles.is_empty() || !self.takes_meshes() {
            return;
        }
        let Some(registered) = self.states.get(state.index as usize) else { return };
        let batch = &mut self.batch;
        let Some(bins) = batch.bins.get_mut(bands) else { return };
        let index = batch.commands.len() as u32;
        for bin in bins {
            bin.push(index);
        }
        let first_float = batch.vertices.push_all(vertices, registered.varying_count) as u32;
        let first_triangle = batch.mesh_triangles.len() as u32;
        batch.mesh_triangles.extend_from_slice(triangles);
        let mesh = QueuedMesh { first_float, vertices: vertices.len() as u32, first_triangle, triangles: triangles.len() as u32 };
        batch.commands.push(Command { kind: Kind::TriangleMesh, shading, state: state.index, size: 0.0, first_float: batch.meshes.len() as u32 });
        batch.meshes.push(mesh);
    }

    /// Queues a clear of `rect` (framebuffer rows and columns, inside the framebuffer; not
    /// empty).
    pub fn clear(&mut self, clear: Clear, rect: PixelRect) {
        let bands = rect.y0.max(0) as usize / BAND_ROWS..(rect.y1.max(1) as usize - 1) / BAND_ROWS + 1;
        let first_float = self.batch.clears.len() as u32;
        self.batch.clears.push((clear, rect));
        self.push_band_operation(Kind::Clear, bands, first_float);
    }

    /// Queues a copy of the whole colour buffer into `frame` (of the framebuffer's size), into
    /// every band.
    pub fn present(&mut self, frame: Arc<PresentedFrame>) {
        let first_float = self.batch.presents.len() as u32;
        self.batch.presents.push(frame);
        self.push_band_operation(Kind::Present, 0..self.batch.bins.len(), first_float);
    }

    /// Queues an operation on whole bands (a clear or a present: no state, no vertices) into
    /// the bins of `bands`; `at` indexes its own list.
    fn push_band_operation(&mut self, kind: Kind, bands: Range<usize>, at: u32) {
        let batch = &mut self.batch;
        let index = batch.commands.len() as u32;
        for bin in batch.bins.get_mut(bands).into_iter().flatten() {
            bin.push(index);
        }
        batch.commands.push(Command { kind, shading: Shading::Flat, state: NO_STATE, size: 0.0, first_float: at });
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
        debug_assert!(self.lent.is_none(), "the background drawer still holds the pixels");
        self.batch.draw(&self.states, pixels, width, height, self.threads);
        self.batch.clear();
        self.limit = FIRST_QUEUE_LIMIT;
        if free_states && !self.states.is_empty() {
            self.states.clear();
            self.generation += 1;
        }
    }

    /// Hands the queue to the background drawer and empties it (the states stay). The first
    /// job in flight takes the framebuffer's pixels (`take_pixels`) until
    /// [`Deferred::collect`] gives them back. False, queue untouched, when there is no
    /// background drawer (one thread, or no thread could be started): the caller then
    /// collects and draws the queue itself.
    pub fn draw_in_background(&mut self, take_pixels: impl FnOnce() -> Pixels, width: usize, height: usize) -> bool {
        if self.threads < 2 || self.batch.commands.is_empty() {
            return false;
        }
        if self.drawer.is_none() && self.in_flight.is_empty() {
            self.drawer = BackgroundDrawer::start();
        }
        self.make_room_in_flight();
        let Some(drawer) = &self.drawer else { return false };
        let pixels = self.lent.get_or_insert_with(|| Arc::new(LentPixels::new(take_pixels(), width, height))).clone();
        let next = self.spares.pop().unwrap_or_else(|| Batch::new(height));
        let batch = std::mem::replace(&mut self.batch, next);
        let number = self.jobs + 1;
        let job = Job { batch, states: self.states.clone(), pixels, progress: self.progress.clone(), number, width, height, threads: self.threads - 1, next_band: AtomicUsize::new(0) };
        let job = Arc::new(job);
        if drawer.jobs.send(job.clone()).is_err() {
            // The drawer is gone: take the queue back (the caller draws it).
            self.drawer = None;
            if let Ok(job) = Arc::try_unwrap(job) {
                let next = std::mem::replace(&mut self.batch, job.batch);
                self.spares.push(next);
            }
            return false;
        }
        self.jobs = number;
        self.in_flight.push_back(job);
        self.limit = (self.limit * 2).min(QUEUE_LIMIT);
        true
    }

    /// After the job holding a presented frame has been handed out: waits, helping to draw,
    /// until the frame presented before it is drawn. So the context queues at most one frame
    /// ahead of the drawer, and over a run a frame takes as long as drawing one does.
    pub fn end_frame(&mut self) {
        let previous = std::mem::replace(&mut self.frame_end, self.jobs);
        while self.in_flight.front().is_some_and(|job| job.number <= previous) {
            self.collect_oldest();
        }
    }

    /// Before another job is handed out: collects the jobs the drawer is done with, helps
    /// draw while it has more than the one it is drawing, and waits for the oldest only when
    /// every job in flight is claimed and there is no room for another.
    fn make_room_in_flight(&mut self) {
        loop {
            self.collect_finished();
            if self.in_flight.len() < HELP_DEPTH {
                return;
            }
            match self.in_flight.iter().find(|job| !job.all_claimed()) {
                Some(job) => job.clone().draw_claimed_bands(),
                None if self.in_flight.len() >= MAX_IN_FLIGHT => self.collect_oldest(),
                None => return,
            }
        }
    }

    /// Collects, without waiting, the jobs the drawer has said it is done with.
    fn collect_finished(&mut self) {
        while !self.in_flight.is_empty() && self.drawer.as_ref().is_some_and(|d| d.done.try_recv().is_ok()) {
            self.collect_front();
        }
    }

    /// Helps draw the oldest job, waits for the drawer to be done with it and collects it.
    fn collect_oldest(&mut self) {
        let Some(job) = self.in_flight.front() else { return };
        job.draw_claimed_bands();
        let drawer_done = self.drawer.as_ref().is_some_and(|d| d.done.recv().is_ok());
        if !drawer_done {
            // The drawer died (its threads have marked the bands they had claimed while
            // unwinding); this thread draws what is left from now on.
            self.drawer = None;
        }
        self.collect_front();
    }

    /// Takes the oldest job out of flight, every band of it drawn, and keeps its batch.
    fn collect_front(&mut self) {
        let Some(job) = self.in_flight.pop_front() else { return };
        if let Ok(mut job) = Arc::try_unwrap(job) {
            job.batch.clear();
            self.spares.push(job.batch);
        }
    }

    /// Draws every job in flight to the end (helping the drawer) and gives back the pixels
    /// (`None` when none were lent).
    pub fn collect(&mut self) -> Option<Pixels> {
        while !self.in_flight.is_empty() {
            self.collect_oldest();
        }
        self.lent.take().map(LentPixels::give_back)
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
    queued: QueuedPrimitives<'q>,
    clears: &'q [(Clear, PixelRect)],
    presents: &'q [Arc<PresentedFrame>],
    states: &'q [Arc<RasterState>],
    bins: &'q [Vec<u32>],
    width: usize,
    height: usize,
}

impl Queue<'_> {
    /// Draws the band's bin, one run of primitives sharing a state at a time, with the
    /// thread's `scratch`.
    fn draw_band(&self, band: Band, scratch: &mut Scratch) {
        let Band { index, color, depth, stencil } = band;
        let first_row = index * BAND_ROWS;
        let rows = color.len() / self.width;
        let rect = PixelRect { x0: 0, y0: first_row as i32, x1: self.width as i32, y1: (first_row + rows) as i32 };
        let mut rest = self.bins[index].as_slice();
        while let Some(&first) = rest.first() {
            let command = &self.queued.commands[first as usize];
            match command.kind {
                Kind::Clear => {
                    if let Some(&(clear, rect)) = self.clears.get(command.first_float as usize) {
                        let target = ClearTarget { color: &mut *color, depth: &mut *depth, stencil: &mut *stencil, width: self.width, first_row };
                        clear.apply(target, rect);
                    }
                    rest = &rest[1..];
                    continue;
                }
                Kind::Present => {
                    if let Some(frame) = self.presents.get(command.first_float as usize) {
                        // SAFETY: these rows are this band's, drawn by this thread alone.
                        unsafe { frame.copy_rows(first_row, color) };
                    }
                    rest = &rest[1..];
                    continue;
                }
                Kind::Triangle | Kind::TriangleMesh | Kind::Line | Kind::Point => {}
            }
            let (run, state_index) = self.same_state_run(rest);
            rest = &rest[run.len()..];
            let Some(state) = self.states.get(state_index) else { continue };
            let clip = raster_clip(self.width, self.height, state.ops.scissor, Some(rect));
            if clip.is_empty() {
                // The scissor box leaves nothing of this band: the run draws no pixel here.
                continue;
            }
            let target = PixelTarget { color: &mut *color, depth: &mut *depth, stencil: &mut *stencil, width: self.width, height: self.height, first_row };
            state.program.draw(BandJob { run, queued: self.queued, state, target, clip, band: index, scratch });
        }
    }

    /// The leading commands of `bin` (not empty) that share the first one's state, and that
    /// state's index.
    fn same_state_run<'b>(&self, bin: &'b [u32]) -> (&'b [u32], usize) {
        let state = |c: u32| self.queued.commands[c as usize].state;
        let first = state(bin[0]);
        let len = bin.iter().position(|&c| state(c) != first).unwrap_or(bin.len());
        (&bin[..len], first as usize)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::ColorShader;

    /// A queue of `count` triangles covering the whole `width` x `height` frame in `rgba`.
    fn covering_batch(width: usize, height: usize, rgba: [f32; 4], count: usize) -> (Batch, Vec<Arc<RasterState>>) {
        let mut queue = Deferred::new(height);
        let id = queue.register(RasterState { ops: FragmentOps::default(), varying_count: 4, program: Arc::new(ColorShader), samples: None });
        let corner = |x: f32, y: f32| {
            let mut v = RasterVertex { x, y, z: 0.5, inv_w: 1.0, ..RasterVertex::default() };
            v.varyings[..4].copy_from_slice(&rgba);
            v
        };
        let (w, h) = (width as f32, height as f32);
        let tri = [corner(-1.0, -1.0), corner(2.0 * w + 2.0, -1.0), corner(-1.0, 2.0 * h + 2.0)];
        for _ in 0..count {
            queue.triangle(tri.each_ref(), Shading::Smooth, id);
        }
        (std::mem::replace(&mut queue.batch, Batch::new(height)), queue.states)
    }

    #[test]
    fn a_job_draws_a_band_only_once_the_job_before_has_finished_it() {
        // One band; the second job is started at once on this thread while the first, much
        // longer, has only just been handed to another: its band must wait, and end on top.
        let (width, height) = (64, BAND_ROWS);
        let pixels = Pixels { color: vec![[0; 4]; width * height], depth: vec![0; width * height], stencil: vec![0; width * height] };
        let lent = Arc::new(LentPixels::new(pixels, width, height));
        let progress = Arc::new(BandProgress::new(1));
        let job = |number: u64, rgba: [f32; 4], count: usize| {
            let (batch, states) = covering_batch(width, height, rgba, count);
            Arc::new(Job { batch, states, pixels: lent.clone(), progress: progress.clone(), number, width, height, threads: 1, next_band: AtomicUsize::new(0) })
        };
        let (first, second) = (job(1, [1.0, 0.0, 0.0, 1.0], 400), job(2, [0.0, 1.0, 0.0, 1.0], 1));
        let drawer = std::thread::spawn(move || first.draw_claimed_bands());
        second.draw_claimed_bands();
        drawer.join().unwrap();
        drop(second);
        let pixels = LentPixels::give_back(lent);
        assert!(pixels.color.iter().all(|&c| c == [0, 255, 0, 255]), "the second job's colour is on top");
        assert_eq!(progress.drawn[0].load(Ordering::Relaxed), 2);
    }
}
