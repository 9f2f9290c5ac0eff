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

use super::plane::PixelTarget;
use super::primitives::{raster_clip, DrawInto};
use super::{FragmentOps, FragmentShader, PixelRect, RasterVertex, Shading};
use std::sync::{Arc, OnceLock};

/// Framebuffer rows per band: small enough to balance two threads on small frames, large
/// enough that a triangle rarely straddles two bands.
pub const BAND_ROWS: usize = 16;

/// Primitives queued before the queue is drawn (bounded so that the queue stays in cache).
const QUEUE_LIMIT: usize = 8192;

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

/// A queued primitive, in GL window coordinates.
#[derive(Clone, Copy, Debug)]
enum Command {
    Triangle { v: [RasterVertex; 3], shading: Shading, state: u32 },
    Line { v: [RasterVertex; 2], width: f32, shading: Shading, state: u32 },
    Point { v: RasterVertex, size: f32, shading: Shading, state: u32 },
}

impl Command {
    fn state(&self) -> u32 {
        match *self {
            Command::Triangle { state, .. } | Command::Line { state, .. } | Command::Point { state, .. } => state,
        }
    }

    /// The framebuffer rows the primitive may touch, generously rounded; `None` when it may
    /// touch any row (coordinates that are not finite).
    fn rows(&self) -> Option<(f32, f32)> {
        let (lo, hi, margin) = match self {
            Command::Triangle { v, .. } => (v[0].y.min(v[1].y).min(v[2].y), v[0].y.max(v[1].y).max(v[2].y), 0.0),
            Command::Line { v, width, .. } => (v[0].y.min(v[1].y), v[0].y.max(v[1].y), width.abs() * 0.5),
            Command::Point { v, size, .. } => (v.y, v.y, size.abs() * 0.5),
        };
        let (lo, hi) = (lo - margin - 2.0, hi + margin + 2.0);
        (lo.is_finite() && hi.is_finite()).then_some((lo, hi))
    }
}

/// A fragment shader behind a trait object, called once per primitive and band (not per
/// fragment), so the fragment loops stay specialised to the concrete shader.
pub trait ShaderProgram: Send + Sync {
    fn draw(&self, job: BandJob);
}

impl<S: FragmentShader + Send + Sync> ShaderProgram for S {
    fn draw(&self, job: BandJob) {
        job.run(self);
    }
}

/// One queued primitive to draw into one band.
pub struct BandJob<'a, 'b> {
    command: &'b Command,
    state: &'b RasterState,
    target: PixelTarget<'a>,
    band: PixelRect,
}

impl BandJob<'_, '_> {
    fn run<S: FragmentShader>(self, shader: &S) {
        let s = self.state;
        let clip = raster_clip(self.target.width, self.target.height, s.ops.scissor, Some(self.band));
        let mut into = DrawInto { target: self.target, ops: &s.ops, shader, clip, varying_count: s.varying_count };
        match self.command {
            Command::Triangle { v, shading, .. } => into.triangle(v, *shading),
            Command::Line { v, width, shading, .. } => into.line(v, *width, *shading),
            Command::Point { v, size, shading, .. } => into.point(v, *size, *shading),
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

/// The queue of a framebuffer.
pub struct Deferred {
    commands: Vec<Command>,
    states: Vec<RasterState>,
    /// Per band, the indices of the commands that may touch it, in submission order.
    bins: Vec<Vec<u32>>,
    generation: u64,
    threads: usize,
}

impl Deferred {
    pub fn new(height: usize) -> Self {
        Deferred {
            commands: Vec::new(),
            states: Vec::new(),
            bins: (0..height.div_ceil(BAND_ROWS)).map(|_| Vec::new()).collect(),
            generation: 0,
            threads: default_threads(),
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
        self.states.push(state);
        StateId { index: self.states.len() as u32 - 1, generation: self.generation }
    }

    pub fn is_full(&self) -> bool {
        self.commands.len() >= QUEUE_LIMIT
    }

    fn push(&mut self, command: Command, height: usize) {
        let index = self.commands.len() as u32;
        let bands = self.bins.len();
        let (first, last) = match command.rows() {
            // Wholly above or below the framebuffer: nothing to draw.
            Some((lo, hi)) if hi < 0.0 || lo > height as f32 => return,
            Some((lo, hi)) => {
                let row = |y: f32| (y.max(0.0) as usize).min(height.saturating_sub(1));
                (row(lo) / BAND_ROWS, row(hi) / BAND_ROWS)
            }
            None => (0, bands.saturating_sub(1)),
        };
        for bin in &mut self.bins[first.min(bands)..(last + 1).min(bands)] {
            bin.push(index);
        }
        self.commands.push(command);
    }

    pub fn triangle(&mut self, v: &[RasterVertex; 3], shading: Shading, state: StateId, height: usize) {
        self.push(Command::Triangle { v: *v, shading, state: state.index }, height);
    }

    pub fn line(&mut self, v: &[RasterVertex; 2], width: f32, shading: Shading, state: StateId, height: usize) {
        self.push(Command::Line { v: *v, width, shading, state: state.index }, height);
    }

    pub fn point(&mut self, v: &RasterVertex, size: f32, shading: Shading, state: StateId, height: usize) {
        self.push(Command::Point { v: *v, size, shading, state: state.index }, height);
    }

    /// Draws every queued primitive into `color` and `depth` (a framebuffer of `width` x
    /// `height`) and empties the queue. With `free_states`, the registered states go too.
    pub fn draw(&mut self, color: &mut [[u8; 4]], depth: &mut [u32], width: usize, height: usize, free_states: bool) {
        if !self.commands.is_empty() && width > 0 {
            let band_len = BAND_ROWS * width;
            let threads = self.threads.min(self.bins.len()).max(1);
            let mut work: Vec<Vec<Band>> = (0..threads).map(|_| Vec::new()).collect();
            for (i, (c, d)) in color.chunks_mut(band_len).zip(depth.chunks_mut(band_len)).enumerate() {
                if !self.bins[i].is_empty() {
                    work[i % threads].push(Band { index: i, color: c, depth: d });
                }
            }
            let queue = Queue { commands: &self.commands, states: &self.states, bins: &self.bins, width, height };
            let mut work = work.into_iter();
            let mine = work.next().unwrap_or_default();
            std::thread::scope(|scope| {
                for bands in work.filter(|b| !b.is_empty()) {
                    scope.spawn(move || queue.draw_bands(bands));
                }
                queue.draw_bands(mine);
            });
            self.commands.clear();
            for bin in &mut self.bins {
                bin.clear();
            }
        }
        if free_states {
            self.states.clear();
            self.generation += 1;
        }
    }
}

/// The rows of one band, owned by the thread that draws it.
struct Band<'a> {
    index: usize,
    color: &'a mut [[u8; 4]],
    depth: &'a mut [u32],
}

/// What all threads read while drawing a queue.
#[derive(Clone, Copy)]
struct Queue<'q> {
    commands: &'q [Command],
    states: &'q [RasterState],
    bins: &'q [Vec<u32>],
    width: usize,
    height: usize,
}

impl Queue<'_> {
    fn draw_bands(&self, bands: Vec<Band>) {
        for Band { index, color, depth } in bands {
            let first_row = index * BAND_ROWS;
            let rows = color.len() / self.width;
            let rect = PixelRect { x0: 0, y0: first_row as i32, x1: self.width as i32, y1: (first_row + rows) as i32 };
            for &c in &self.bins[index] {
                let command = &self.commands[c as usize];
                let Some(state) = self.states.get(command.state() as usize) else { continue };
                let target = PixelTarget { color: &mut *color, depth: &mut *depth, width: self.width, height: self.height, first_row };
                state.program.draw(BandJob { command, state, target, band: rect });
            }
        }
    }
}
