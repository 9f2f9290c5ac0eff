//! The fragment loop: a primitive's spans (from the triangle, line and point set-ups) walked
//! in groups of lanes, rows or 2x2 quad rows, each group's varyings evaluated from the
//! primitive's planes (`planes.rs`), shaded by the primitive's [`FragmentShader`] (with the
//! window positions and quad derivatives of `fragments.rs` for a shader that reads them),
//! then depth-tested and written, or handed to the full per-fragment path of
//! `fragment_ops.rs`. Coordinates are in raster space (see `planes.rs`).

use super::simd;
use super::fragment_queue::{BlockShader, FragmentQueue, BLOCK};
use super::fragments::{Fragments, Place};
use super::planes::{Interpolants, Plane};
use super::{DepthFunc, FragmentOps, FragmentShader, SampleCounter, DEPTH_MAX, MAX_VARYINGS};
#[cfg(test)]
use super::Framebuffer;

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

/// How many pixels of a span are shaded together: 4 (SSE2, which every x86_64 has), or 8 on
/// long spans when the CPU has AVX2. The lanes are independent: each computes exactly what the
/// one-pixel formula computes, in the same order, so SIMD of any width gives the same bits (no
/// FMA, no reassociation).
pub const LANES: usize = 4;
const WIDE_LANES: usize = 8;

/// Spans at least this long use [`WIDE_LANES`] when the CPU allows: a group of 8 lanes costs
/// about as many instructions as one of 4, so from 4 pixels on (which often straddle two
/// groups of 4) the wide groups win (docs/performance.md has the threshold measured).
const WIDE_SPAN: i32 = 4;

/// One value per lane.
pub type Lanes<const L: usize = LANES> = [f32; L];

/// Tests turn the wide groups off to compare both widths (which must give the same bits, so
/// other tests running meanwhile are unaffected).
#[cfg(test)]
pub(crate) static NARROW_ONLY: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Tests turn the quad-row groups off to compare them with rows shaded one at a time (which
/// must give the same bits).
#[cfg(test)]
pub(crate) static ROWS_ONLY: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Tests turn the precomputed colour of flat primitives off, to compare it with shading every
/// fragment (which must give the same bits).
#[cfg(test)]
pub(crate) static SHADE_FLAT: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

#[inline(always)]
fn rows_only() -> bool {
    #[cfg(test)]
    return ROWS_ONLY.load(std::sync::atomic::Ordering::Relaxed);
    #[cfg(not(test))]
    false
}

/// Whether the CPU runs AVX2 (detected once, kept where one relaxed load reads it).
#[inline]
pub(crate) fn has_avx2() -> bool {
    use std::sync::atomic::{AtomicU8, Ordering};
    /// 0: not yet detected, 1: no, 2: yes.
    static DETECTED: AtomicU8 = AtomicU8::new(0);
    #[cfg(test)]
    if NARROW_ONLY.load(Ordering::Relaxed) {
        return false;
    }
    match DETECTED.load(Ordering::Relaxed) {
        0 => {
            let yes = detect_avx2();
            DETECTED.store(1 + yes as u8, Ordering::Relaxed);
            yes
        }
        state => state == 2,
    }
}

#[cold]
fn detect_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// All ones in the odd lanes (the right column of each quad), for bitwise selects.
const ODD_LANES: [u32; WIDE_LANES] = [0, !0, 0, !0, 0, !0, 0, !0];

/// `LANES_BELOW[n]` has all ones in lanes `0..n`: lanes `first..end` are live in
/// `LANES_BELOW[end] & !LANES_BELOW[first]`.
const LANES_BELOW: [[u32; WIDE_LANES]; WIDE_LANES + 1] = {
    let mut table = [[0; WIDE_LANES]; WIDE_LANES + 1];
    let mut n = 0;
    while n <= WIDE_LANES {
        let mut k = 0;
        while k < n {
            table[n][k] = !0;
            k += 1;
        }
        n += 1;
    }
    table
};

/// Lanes start at an even x, so lane `k` is in the right column of its quad exactly when `k`
/// is odd, and its quad's x is `x + (k & !1)`.
#[inline(always)]
fn quad_x_lanes<const L: usize>(x: i32) -> Lanes<L> {
    let mut q = [0.0; L];
    for (k, v) in q.iter_mut().enumerate() {
        *v = (x + (k & !1) as i32) as f32;
    }
    q
}

impl Plane {
    /// The value at every lane of a row whose quad-row term is `row_term`: the quad's base
    /// value, plus `dadx` in the right column, plus `dady` in the bottom row (see the top).
    /// [`Plane::lanes`] for the group starting at the even column `x` (whose quads start at
    /// `quad_x`), in SIMD where there is a version for `L` lanes.
    #[inline(always)]
    fn lanes_at<const BOTTOM: bool, const L: usize>(&self, x: i32, quad_x: &Lanes<L>, row_term: f32) -> Lanes<L> {
        simd::plane_lanes::<BOTTOM, L>(self, x, row_term).unwrap_or_else(|| self.lanes::<BOTTOM, L>(quad_x, row_term))
    }

    /// The values at a quad-row group (see [`FragmentSink::quad_row_lanes`]): the top row's `C`
    /// lanes, then the bottom row's, in SIMD where there is a version for `L` lanes.
    #[inline(always)]
    fn quad_row_lanes_at<const C: usize, const L: usize>(&self, x: i32, quad_x: &Lanes<C>, row_term: f32) -> Lanes<L> {
        simd::quad_row_plane_lanes::<L>(self, x, row_term).unwrap_or_else(|| self.quad_row_lanes::<C, L>(quad_x, row_term))
    }

    #[inline(always)]
    fn quad_row_lanes<const C: usize, const L: usize>(&self, quad_x: &Lanes<C>, row_term: f32) -> Lanes<L> {
        let top = self.lanes::<false, C>(quad_x, row_term);
        std::array::from_fn(|k| if k < C { top[k] } else { top[k - C] + self.dady })
    }

    #[inline(always)]
    fn lanes<const BOTTOM: bool, const L: usize>(&self, quad_x: &Lanes<L>, row_term: f32) -> Lanes<L> {
        let mut out = [0.0; L];
        for k in 0..L {
            let v = (self.a0 + self.dadx * quad_x[k]) + row_term;
            // A select, not `v + (odd ? dadx : 0)`: adding zero would turn -0 into +0. As a
            // bitwise select on every lane it compiles to SIMD without shuffles.
            let odd = ODD_LANES[k];
            let v = f32::from_bits(((v + self.dadx).to_bits() & odd) | (v.to_bits() & !odd));
            out[k] = if BOTTOM { v + self.dady } else { v };
        }
        out
    }
}

/// The pixels a sink writes: the rows `first_row..first_row + rows` of the framebuffer (GL row
/// numbers, bottom up), so that threads can each own a band of rows.
pub(crate) struct PixelTarget<'a> {
    pub color: &'a mut [[u8; 4]],
    pub depth: &'a mut [u32],
    pub stencil: &'a mut [u8],
    pub width: usize,
    /// The framebuffer's full height, to turn raster rows into framebuffer rows.
    pub height: usize,
    pub first_row: usize,
}

impl<'a> PixelTarget<'a> {
    #[cfg(test)]
    pub fn whole(fb: &'a mut Framebuffer) -> PixelTarget<'a> {
        let (width, height) = (fb.width(), fb.height());
        PixelTarget { color: &mut fb.color, depth: &mut fb.depth, stencil: &mut fb.stencil, width, height, first_row: 0 }
    }

    /// The depth and colour of the `N` pixels from `index`, where `row_start(row) <= index`
    /// and `index + N <= row_start(row) + width` for a row that [`Self::holds_row`] said is
    /// the target's.
    #[inline(always)]
    pub(crate) fn group<const N: usize>(&mut self, index: usize) -> (&mut [u32; N], &mut [[u8; 4]; N]) {
        debug_assert!(index + N <= self.depth.len() && index + N <= self.color.len());
        // SAFETY: the pixels index..index + N lie in a row of the target (see above), and both
        // arrays hold all of the target's rows.
        unsafe { (&mut *(self.depth.as_mut_ptr().add(index) as *mut [u32; N]), &mut *(self.color.as_mut_ptr().add(index) as *mut [[u8; 4]; N])) }
    }

    /// Whether the pixels of a row starting at `row_start` are in both arrays (always true of
    /// a clipped row: checked once per row rather than per group of pixels).
    #[inline(always)]
    pub(crate) fn holds_row(&self, row_start: usize) -> bool {
        row_start.checked_add(self.width).is_some_and(|end| end <= self.depth.len() && end <= self.color.len())
    }

    /// The index of the first pixel of raster row `row`, which the caller has clipped to the
    /// target's rows.
    #[inline(always)]
    pub(crate) fn row_start(&self, row: i32) -> usize {
        (self.height - 1 - row as usize - self.first_row) * self.width
    }
}

/// The depth comparisons as constants. The span loops of the common ones (none, LESS, LEQUAL)
/// are compiled once per function for the shaders that ask ([`FragmentShader::PER_DEPTH_TEST`]);
/// every other comparison runs in the loops compiled for `ANY`, which look the function up
/// once per group of lanes. Each copy of a span loop is a large share of the library's
/// compile time, and the rarer functions gain nothing measurable from one of their own.
mod depth_code {
    pub const NONE: u8 = 0;
    pub const NEVER: u8 = 1;
    pub const LESS: u8 = 2;
    pub const EQUAL: u8 = 3;
    pub const LEQUAL: u8 = 4;
    pub const GREATER: u8 = 5;
    pub const NOTEQUAL: u8 = 6;
    pub const GEQUAL: u8 = 7;
    pub const ALWAYS: u8 = 8;
    /// Not a function: the loops that read the function from [`super::PrimitiveTerms`].
    pub const ANY: u8 = 9;
}

fn depth_code(test: Option<DepthFunc>) -> u8 {
    use depth_code::*;
    match test {
        None => NONE,
        Some(DepthFunc::Never) => NEVER,
        Some(DepthFunc::Less) => LESS,
        Some(DepthFunc::Equal) => EQUAL,
        Some(DepthFunc::LessEqual) => LEQUAL,
        Some(DepthFunc::Greater) => GREATER,
        Some(DepthFunc::NotEqual) => NOTEQUAL,
        Some(DepthFunc::GreaterEqual) => GEQUAL,
        Some(DepthFunc::Always) => ALWAYS,
    }
}

/// Clears the lanes of `pass` whose incoming depth `z` fails the comparison `code` against
/// the stored `depth`: one branch per group, then the comparison's own loop.
#[inline(always)]
fn depth_test_lanes<const TEST: u8, const L: usize>(code: u8, z: &[u32; L], depth: &[u32; L], pass: &mut [u32; L]) {
    use depth_code::*;
    if TEST != ANY {
        return depth_test_lanes_as::<TEST, L>(z, depth, pass);
    }
    match code {
        NEVER => depth_test_lanes_as::<NEVER, L>(z, depth, pass),
        LESS => depth_test_lanes_as::<LESS, L>(z, depth, pass),
        EQUAL => depth_test_lanes_as::<EQUAL, L>(z, depth, pass),
        LEQUAL => depth_test_lanes_as::<LEQUAL, L>(z, depth, pass),
        GREATER => depth_test_lanes_as::<GREATER, L>(z, depth, pass),
        NOTEQUAL => depth_test_lanes_as::<NOTEQUAL, L>(z, depth, pass),
        GEQUAL => depth_test_lanes_as::<GEQUAL, L>(z, depth, pass),
        _ => {}
    }
}

#[inline(always)]
fn depth_test_lanes_as<const TEST: u8, const L: usize>(z: &[u32; L], depth: &[u32; L], pass: &mut [u32; L]) {
    for k in 0..L {
        pass[k] &= mask(depth_passes::<TEST>(z[k], depth[k]));
    }
}

#[inline(always)]
fn depth_passes<const TEST: u8>(incoming: u32, stored: u32) -> bool {
    use depth_code::*;
    match TEST {
        NEVER => false,
        LESS => incoming < stored,
        EQUAL => incoming == stored,
        LEQUAL => incoming <= stored,
        GREATER => incoming > stored,
        NOTEQUAL => incoming != stored,
        GEQUAL => incoming >= stored,
        _ => true,
    }
}

/// [`fragment_depth_to_u24`] on every lane, in a form that compiles to SIMD: the clamp first,
/// then a truncation that cannot overflow.
#[inline(always)]
fn depth_lanes<const L: usize>(z: &Lanes<L>) -> [u32; L] {
    simd::depth_lanes(z).unwrap_or_else(|| scalar_depth_lanes(z))
}

#[inline(always)]
fn scalar_depth_lanes<const L: usize>(z: &Lanes<L>) -> [u32; L] {
    let mut out = [0; L];
    for k in 0..L {
        let scaled = z[k] * DEPTH_MAX as f32;
        // NaN and negatives give 0, everything from DEPTH_MAX up gives DEPTH_MAX: the same as
        // a saturating `as u32` followed by `min(DEPTH_MAX)`.
        let s = if scaled > 0.0 { scaled } else { 0.0 };
        let s = if s < DEPTH_MAX as f32 { s } else { DEPTH_MAX as f32 };
        // SAFETY: `s` is a number in [0, DEPTH_MAX], which an i32 holds.
        out[k] = unsafe { s.to_int_unchecked::<i32>() } as u32;
    }
    out
}

/// [`channel_to_u8`](super::channel_to_u8) on every lane, as a byte in a u32.
/// The four channels converted by [`channel_lanes`] and packed as RGBA bytes in a u32.
#[inline(always)]
fn packed_colors<const L: usize>(rgba: &[Lanes<L>; 4]) -> [u32; L] {
    simd::packed_colors(rgba).unwrap_or_else(|| scalar_packed_colors(rgba))
}

#[inline(always)]
fn scalar_packed_colors<const L: usize>(rgba: &[Lanes<L>; 4]) -> [u32; L] {
    let [r, g, b, a] = rgba.each_ref().map(channel_lanes);
    std::array::from_fn(|k| r[k] | (g[k] << 8) | (b[k] << 16) | (a[k] << 24))
}

#[inline(always)]
fn channel_lanes<const L: usize>(c: &Lanes<L>) -> [u32; L] {
    const ROUNDER: f32 = 8_388_608.0;
    let mut out = [0; L];
    for k in 0..L {
        // `c > 0` is false for NaN, so NaN becomes 0 as in `channel_to_u8`; -0 becomes +0,
        // which converts to the same 0.
        let v = if c[k] > 0.0 { c[k] } else { 0.0 };
        let v = if v < 1.0 { v } else { 1.0 };
        let rounded = (v * 255.0 + ROUNDER) - ROUNDER;
        // SAFETY: `rounded` is a whole number in [0, 255].
        out[k] = unsafe { rounded.to_int_unchecked::<i32>() } as u32;
    }
    out
}

/// All ones where `cond` holds, for bitwise selects.
#[inline(always)]
fn mask(cond: bool) -> u32 {
    (cond as u32).wrapping_neg()
}

/// The pixels `x0..x1` of one row (none when `x0 >= x1`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct RowSpan {
    pub x0: i32,
    pub x1: i32,
}

impl RowSpan {
    /// No pixel, and out of the way of the other row's span when a quad row's two spans are
    /// joined (the least `x0`, the largest `x1`); far enough from i32's ends that a width
    /// computed from it does not overflow.
    pub(crate) const EMPTY: RowSpan = RowSpan { x0: 1 << 30, x1: -(1 << 30) };

    #[inline(always)]
    fn is_empty(&self) -> bool {
        self.x0 >= self.x1
    }

    /// Long enough to fill the groups of one row: such rows are shaded one at a time.
    #[inline(always)]
    fn is_long(&self) -> bool {
        self.x1 - self.x0 >= LONG_SPAN
    }
}

/// Two rows both at least this long are shaded one row at a time: their groups are full
/// either way, and the row loop reads and writes the pixels in place where the quad-row loop
/// copies two rows in and out: on big quads, far fewer instructions than sending every pair
/// of rows through the quad-row loop (docs/performance.md).
const LONG_SPAN: i32 = 16;

/// The live lanes of the quad-row group at the even column `x` (see
/// [`FragmentSink::quad_row_lanes`]): lane `k < C` is column `x + k` of the top row, lane
/// `C + k` the same column of the bottom row.
#[inline(always)]
fn quad_row_live<const C: usize, const L: usize>(x: i32, top: RowSpan, bottom: RowSpan) -> [u32; L] {
    std::array::from_fn(|k| {
        let (span, column) = if k < C { (top, x + k as i32) } else { (bottom, x + (k - C) as i32) };
        mask(column >= span.x0 && column < span.x1)
    })
}

/// The span loop of [`FragmentSink::spans_batch`] for the common fragment operations. Where both
/// rows of a quad row are covered, they are shaded together, a quad row at a time, which fills
/// the lanes better than two short spans do and pays the per-span work once. With AVX2 the
/// primitive hands its spans over a quad row at a time ([`Spans::each_quad_row`], without a
/// branch per row); otherwise [`QuadRowsOfSpans`] pairs its spans up. `WIDE`: the CPU has
/// AVX2.
struct QuadRowWalk<'w, 'a, S: FragmentShader, const TEST: u8, const WIDE: bool, const FLAT: bool> {
    sink: &'w mut FragmentSink<'a, S>,
    interp: &'w Interpolants,
    prim: PrimitiveTerms,
}

impl<S: FragmentShader, const TEST: u8, const WIDE: bool, const FLAT: bool> QuadRowVisitor for QuadRowWalk<'_, '_, S, TEST, WIDE, FLAT> {
    /// Both rows together where both have a span and not both are long; else each row with a
    /// span on its own. Inlined, this is the bulk of a walk's code (a copy of the shading for
    /// each span loop), so a walk inlines it in as few places as it can. (The lone rows are
    /// walked at two call sites: one loop for both measured more instructions,
    /// docs/performance.md.)
    #[inline(always)]
    fn quad_row(&mut self, top_row: i32, top: RowSpan, bottom: RowSpan) {
        let both = !top.is_empty() && !bottom.is_empty();
        if both && !(top.is_long() && bottom.is_long()) && !rows_only() {
            return self.sink.quad_row::<TEST, WIDE, FLAT>(self.interp, self.prim, top_row, top, bottom);
        }
        if !top.is_empty() {
            self.sink.one_row::<TEST, WIDE, FLAT>(self.interp, self.prim, top_row, top);
        }
        if !bottom.is_empty() {
            self.sink.one_row::<TEST, WIDE, FLAT>(self.interp, self.prim, top_row + 1, bottom);
        }
    }
}

impl<S: FragmentShader, const TEST: u8, const WIDE: bool, const FLAT: bool> QuadRowWalk<'_, '_, S, TEST, WIDE, FLAT> {
    /// [`QuadRowVisitor::quad_row`] in a call of its own, for the walks that visit quad rows
    /// from several places (see [`QuadRowsOfSpans`]): one copy of the span loops serves them.
    /// Without AVX2.
    #[inline(never)]
    fn quad_row_apart(&mut self, top_row: i32, top: RowSpan, bottom: RowSpan) {
        self.quad_row(top_row, top, bottom)
    }

    /// [`QuadRowWalk::quad_row_apart`] compiled for AVX2, as the wide groups need.
    ///
    /// # Safety
    /// The CPU has AVX2.
    #[inline(never)]
    #[cfg_attr(target_arch = "x86_64", target_feature(enable = "avx2"))]
    unsafe fn quad_row_apart_avx2(&mut self, top_row: i32, top: RowSpan, bottom: RowSpan) {
        self.quad_row(top_row, top, bottom)
    }
}

/// A [`QuadRowWalk`] that visits each quad row with a call ([`QuadRowWalk::quad_row_apart`]).
struct Apart<'v, W>(&'v mut W);

impl<S: FragmentShader, const TEST: u8, const WIDE: bool, const FLAT: bool> QuadRowVisitor for Apart<'_, QuadRowWalk<'_, '_, S, TEST, WIDE, FLAT>> {
    #[inline(always)]
    fn quad_row(&mut self, top_row: i32, top: RowSpan, bottom: RowSpan) {
        if WIDE {
            // SAFETY: WIDE: the CPU has AVX2.
            unsafe { self.0.quad_row_apart_avx2(top_row, top, bottom) }
        } else {
            self.0.quad_row_apart(top_row, top, bottom)
        }
    }
}

/// Pairs a primitive's spans, handed over top to bottom, into quad rows for a
/// [`QuadRowVisitor`]: a span of an even row is held back until the next span shows whether
/// the odd row below it has one too. [`QuadRowsOfSpans::finish`] hands over the last.
struct QuadRowsOfSpans<V: QuadRowVisitor> {
    visitor: V,
    /// An even row's span, waiting for the row below it.
    held: Option<(i32, RowSpan)>,
}

impl<V: QuadRowVisitor> SpanVisitor for QuadRowsOfSpans<V> {
    #[inline(always)]
    fn span(&mut self, row: i32, x0: i32, x1: i32) {
        let span = RowSpan { x0, x1 };
        if let Some((top_row, top)) = self.held.take() {
            if row == top_row + 1 {
                return self.visitor.quad_row(top_row, top, span);
            }
            self.visitor.quad_row(top_row, top, RowSpan::EMPTY);
        }
        if row & 1 == 0 {
            self.held = Some((row, span));
        } else {
            self.visitor.quad_row(row - 1, RowSpan::EMPTY, span);
        }
    }
}

impl<V: QuadRowVisitor> QuadRowsOfSpans<V> {
    fn finish(mut self) {
        if let Some((top_row, top)) = self.held.take() {
            self.visitor.quad_row(top_row, top, RowSpan::EMPTY);
        }
    }
}

/// Where fragments go: the pixels, the per-fragment operations and the shader.
pub(crate) struct FragmentSink<'a, S: FragmentShader> {
    pub target: PixelTarget<'a>,
    pub ops: &'a FragmentOps,
    pub shader: &'a S,
    pub clip: RasterClip,
    /// The fragments of a [`FragmentShader::QUEUED`] shader that passed the depth test and
    /// wait to be shaded (see `fragment_queue.rs`); emptied by [`FragmentSink::finish`].
    pub queue: &'a mut FragmentQueue,
    /// The occlusion query's count, when [`FragmentOps::count_samples`], and the fragments
    /// counted here since (added to it by [`FragmentSink::finish`]).
    pub samples: Option<&'a SampleCounter>,
    pub samples_passed: u64,
}

/// The spans of a primitive, handed one at a time to the span loop.
pub(crate) trait Spans {
    /// Calls `visitor.span(row, x0, x1)` for every span inside `clip` (clipped to it), top to
    /// bottom.
    fn each_span(&self, clip: RasterClip, visitor: &mut impl SpanVisitor);

    /// Whether the primitive is so tall that its spans are likely long: a hint for choosing
    /// the span loop (any answer gives the same pixels).
    fn is_tall(&self) -> bool;

    /// Calls `visitor.quad_row(top_row, top, bottom)`, top to bottom, for every quad row (an
    /// even raster row and the one below it) where either row has a span inside `clip`, with
    /// the same spans as [`Spans::each_span`] gives (clipped; a row without one gets
    /// [`RowSpan::EMPTY`]), and returns true; or, where the primitive's spans are not laid
    /// out for it, does nothing and returns false.
    ///
    /// # Safety
    /// The CPU has AVX2.
    unsafe fn each_quad_row(&self, clip: RasterClip, visitor: &mut impl QuadRowVisitor) -> bool;
}

/// What is done with each quad row of a primitive (see [`Spans::each_quad_row`]).
pub(crate) trait QuadRowVisitor {
    fn quad_row(&mut self, top_row: i32, top: RowSpan, bottom: RowSpan);
}

/// Primitives of at least this many rows are [`Spans::is_tall`].
pub(crate) const TALL_ROWS: i32 = 64;

/// What is done with each span of a primitive: a closure, or a type whose method is inlined
/// into a walk compiled for AVX2 (a closure written in a function without AVX2 is compiled
/// without it, and then calls the SIMD code instead of inlining it).
pub(crate) trait SpanVisitor {
    fn span(&mut self, row: i32, x0: i32, x1: i32);
}

impl<F: FnMut(i32, i32, i32)> SpanVisitor for F {
    #[inline(always)]
    fn span(&mut self, row: i32, x0: i32, x1: i32) {
        self(row, x0, x1)
    }
}

impl<S: FragmentShader> FragmentSink<'_, S> {
    /// Shades every span of each primitive in turn, given as its planes and its coverage. The span loop for the sink's fragment
    /// operations is chosen once here, for all of them, and inlined into the walk over their
    /// spans, rather than chosen for every span (a small triangle's spans are two or three
    /// pixels long).
    pub fn spans_batch<T: Spans>(&mut self, items: &[(Interpolants, T)]) {
        use depth_code::*;
        let clip = self.clip;
        if self.ops.needs_full_path() {
            for (interp, spans) in items {
                spans.each_span(clip, &mut |row, x0, x1| super::fragment_ops::span_with_ops(self, interp, row, x0, x1));
            }
            return;
        }
        let wide = has_avx2();
        match depth_code(self.ops.depth_test) {
            NEVER => {}
            // SAFETY (all): the CPU has AVX2.
            NONE if wide && S::PER_DEPTH_TEST => unsafe { self.spans_batch_avx2::<NONE, T>(items) },
            LESS if wide && S::PER_DEPTH_TEST => unsafe { self.spans_batch_avx2::<LESS, T>(items) },
            LEQUAL if wide && S::PER_DEPTH_TEST => unsafe { self.spans_batch_avx2::<LEQUAL, T>(items) },
            _ if wide => unsafe { self.spans_batch_avx2::<ANY, T>(items) },
            NONE if S::PER_DEPTH_TEST => self.spans_batch_narrow::<NONE, T>(items),
            LESS if S::PER_DEPTH_TEST => self.spans_batch_narrow::<LESS, T>(items),
            LEQUAL if S::PER_DEPTH_TEST => self.spans_batch_narrow::<LEQUAL, T>(items),
            _ => self.spans_batch_narrow::<ANY, T>(items),
        }
    }

    /// The spans of the primitives for the common fragment operations, in groups of 8 lanes, in one
    /// call compiled for AVX2, so that what the groups share (the planes' coefficients in
    /// vector registers) is set up once per primitive.
    #[inline(never)]
    #[cfg_attr(target_arch = "x86_64", target_feature(enable = "avx2"))]
    unsafe fn spans_batch_avx2<const TEST: u8, T: Spans>(&mut self, items: &[(Interpolants, T)]) {
        // The same fragment operations for every item.
        let writes = PrimitiveTerms::writes_of(self.ops);
        for (interp, spans) in items {
            let prim = self.primitive_terms_with(writes, interp);
            if spans.is_tall() {
                self.tall_spans_avx2::<TEST>(interp, prim, spans)
            } else if const { may_be_flat::<S>() } && prim.flat_color.is_some() {
                self.walk_avx2::<TEST, true>(interp, prim, spans)
            } else {
                self.walk_avx2::<TEST, false>(interp, prim, spans)
            }
        }
    }

    /// One primitive's walk for AVX2, in a call of its own: a call a primitive costs little,
    /// while the walks for flat and for shaded colours inlined into one function made it large
    /// enough for the compiler's loop passes to take minutes over it.
    #[inline(never)]
    #[cfg_attr(target_arch = "x86_64", target_feature(enable = "avx2"))]
    unsafe fn walk_avx2<const TEST: u8, const FLAT: bool>(&mut self, interp: &Interpolants, prim: PrimitiveTerms, spans: &impl Spans) {
        self.walk::<TEST, true, FLAT>(interp, prim, spans)
    }

    /// [`FragmentSink::spans_batch_avx2`] in groups of 4 lanes, for a CPU without AVX2.
    #[inline(never)]
    fn spans_batch_narrow<const TEST: u8, T: Spans>(&mut self, items: &[(Interpolants, T)]) {
        for (interp, spans) in items {
            let prim = self.primitive_terms(interp);
            if const { may_be_flat::<S>() } && prim.flat_color.is_some() {
                self.walk::<TEST, false, true>(interp, prim, spans)
            } else {
                self.walk::<TEST, false, false>(interp, prim, spans)
            }
        }
    }

    /// The spans of a tall primitive, mostly long: each in a call of its own, whose loop keeps
    /// the planes in registers (which the walk over short spans, with the quad-row loop beside
    /// the row loop, has too few for).
    #[inline(never)]
    #[cfg_attr(target_arch = "x86_64", target_feature(enable = "avx2"))]
    unsafe fn tall_spans_avx2<const TEST: u8>(&mut self, interp: &Interpolants, prim: PrimitiveTerms, spans: &impl Spans) {
        spans.each_span(self.clip, &mut |row, x0, x1| self.long_span_avx2::<TEST>(interp, prim, row, x0, x1));
    }

    #[inline(never)]
    #[cfg_attr(target_arch = "x86_64", target_feature(enable = "avx2"))]
    unsafe fn long_span_avx2<const TEST: u8>(&mut self, interp: &Interpolants, prim: PrimitiveTerms, row: i32, x0: i32, x1: i32) {
        if row & 1 != 0 {
            self.span_lanes::<TEST, false, true, WIDE_LANES, false>(interp, prim, row, x0, x1)
        } else {
            self.span_lanes::<TEST, false, false, WIDE_LANES, false>(interp, prim, row, x0, x1)
        }
    }

    #[inline(always)]
    fn walk<const TEST: u8, const WIDE: bool, const FLAT: bool>(&mut self, interp: &Interpolants, prim: PrimitiveTerms, spans: &impl Spans) {
        let clip = self.clip;
        // SAFETY: WIDE: the CPU has AVX2.
        if WIDE && unsafe { spans.each_quad_row(clip, &mut QuadRowWalk::<S, TEST, WIDE, FLAT> { sink: self, interp, prim }) } {
            return;
        }
        self.walk_pairs::<TEST, WIDE, FLAT>(interp, prim, spans)
    }

    /// The walk over spans that come one row at a time, paired up into quad rows: without
    /// AVX2, or for the rare coverage without quad rows laid out (see [`Spans::each_quad_row`]).
    /// In a call of its own, so that the walk above keeps its state in registers.
    #[inline(never)]
    fn walk_pairs<const TEST: u8, const WIDE: bool, const FLAT: bool>(&mut self, interp: &Interpolants, prim: PrimitiveTerms, spans: &impl Spans) {
        let clip = self.clip;
        let mut walk = QuadRowWalk::<S, TEST, WIDE, FLAT> { sink: self, interp, prim };
        let mut pairs = QuadRowsOfSpans { visitor: Apart(&mut walk), held: None };
        spans.each_span(clip, &mut pairs);
        pairs.finish();
    }

    #[inline(always)]
    fn one_row<const TEST: u8, const WIDE: bool, const FLAT: bool>(&mut self, interp: &Interpolants, prim: PrimitiveTerms, row: i32, span: RowSpan) {
        let RowSpan { x0, x1 } = span;
        match (row & 1 != 0, WIDE && x1 - x0 >= WIDE_SPAN) {
            (false, false) => self.span_lanes::<TEST, FLAT, false, LANES, true>(interp, prim, row, x0, x1),
            (true, false) => self.span_lanes::<TEST, FLAT, true, LANES, true>(interp, prim, row, x0, x1),
            (false, true) => self.span_lanes::<TEST, FLAT, false, WIDE_LANES, true>(interp, prim, row, x0, x1),
            (true, true) => self.span_lanes::<TEST, FLAT, true, WIDE_LANES, true>(interp, prim, row, x0, x1),
        }
    }

    /// Both rows of the quad row whose top row is the even raster row `top_row`.
    #[inline(always)]
    fn quad_row<const TEST: u8, const WIDE: bool, const FLAT: bool>(&mut self, interp: &Interpolants, prim: PrimitiveTerms, top_row: i32, top: RowSpan, bottom: RowSpan) {
        if WIDE {
            self.quad_row_lanes::<TEST, FLAT, { WIDE_LANES / 2 }, WIDE_LANES>(interp, prim, top_row, top, bottom)
        } else {
            self.quad_row_lanes::<TEST, FLAT, { LANES / 2 }, LANES>(interp, prim, top_row, top, bottom)
        }
    }

    /// Both rows of a quad row, `C` columns at a time from an even column: lanes `0..C` are the
    /// top row's pixels, lanes `C..L` (`L = 2C`) the same columns of the bottom row. A bottom
    /// pixel's value is its top neighbour's plus `dady`, exactly as [`Plane::at`] adds it.
    #[inline(always)]
    fn quad_row_lanes<const TEST: u8, const FLAT: bool, const C: usize, const L: usize>(&mut self, interp: &Interpolants, prim: PrimitiveTerms, top_row: i32, top: RowSpan, bottom: RowSpan) {
        debug_assert!(L == 2 * C && top_row & 1 == 0);
        let rows = RowTerms { quad_y: top_row as f32, prim, height: self.target.height };
        // Framebuffer rows run up and raster rows down, so the bottom row starts a row's width
        // before the top one in memory: it is in the target when the top one is and does not
        // start at index 0.
        let top_start = self.target.row_start(top_row);
        if !(self.target.holds_row(top_start) && top_start >= self.target.width) {
            return;
        }
        let starts = [top_start, top_start - self.target.width];
        let mut x = top.x0.min(bottom.x0) & !1;
        let end = top.x1.max(bottom.x1);
        while x < end {
            let live = quad_row_live::<C, L>(x, top, bottom);
            let quad_x = quad_x_lanes::<C>(x);
            let at = |plane: &Plane| plane.quad_row_lanes_at::<C, L>(x, &quad_x, plane.row_term(rows.quad_y));
            let pixel = |k: usize| starts[k / C] + x as usize + k % C;
            // The same indices as u32 lanes for the fragment queue, in a form that compiles to
            // two broadcasts and an add rather than an index per lane.
            let bases = starts.map(|start| (start + x as usize) as u32);
            let queued_pixel = |k: usize| bases[k / C] + (k % C) as u32;
            let mut depth = [0; L];
            let mut color = [[0; 4]; L];
            let whole = x as usize + C <= self.target.width;
            if whole {
                // Masked-off pixels are loaded and stored back unchanged (their rows are this
                // band's, so no other thread owns them).
                for (half, &start) in starts.iter().enumerate() {
                    let (d, c) = self.target.group::<C>(start + x as usize);
                    depth[half * C..(half + 1) * C].copy_from_slice(d);
                    if !queued::<S, FLAT>() {
                        color[half * C..(half + 1) * C].copy_from_slice(c);
                    }
                }
            } else {
                for k in (0..L).filter(|&k| live[k] != 0) {
                    depth[k] = self.target.depth[pixel(k)];
                    if !queued::<S, FLAT>() {
                        color[k] = self.target.color[pixel(k)];
                    }
                }
            }
            let place = Place::QuadRow { x, top_row };
            if shade_group::<S, TEST, FLAT, L, true>(self.shader, interp, at, place, &rows, live, &mut depth, &mut color, (&mut self.queue, queued_pixel)) {
                if whole {
                    for (half, &start) in starts.iter().enumerate() {
                        let (d, c) = self.target.group::<C>(start + x as usize);
                        d.copy_from_slice(&depth[half * C..(half + 1) * C]);
                        if !queued::<S, FLAT>() {
                            c.copy_from_slice(&color[half * C..(half + 1) * C]);
                        }
                    }
                } else {
                    for k in (0..L).filter(|&k| live[k] != 0) {
                        self.target.depth[pixel(k)] = depth[k];
                        if !queued::<S, FLAT>() {
                            self.target.color[pixel(k)] = color[k];
                        }
                    }
                }
                if queued::<S, FLAT>() {
                    self.shade_queued(false);
                }
            }
            x += C as i32;
        }
    }

    /// Shades pixels `x0 <= x < x1` of raster row `row`; the caller has clipped them.
    #[inline]
    pub fn span(&mut self, interp: &Interpolants, row: i32, x0: i32, x1: i32) {
        if self.ops.needs_full_path() {
            return super::fragment_ops::span_with_ops(self, interp, row, x0, x1);
        }
        use depth_code::*;
        let bottom = row & 1 != 0;
        match (depth_code(self.ops.depth_test), bottom) {
            (NEVER, _) => {}
            (NONE, false) if S::PER_DEPTH_TEST => self.span_tested::<NONE, false>(interp, row, x0, x1),
            (NONE, true) if S::PER_DEPTH_TEST => self.span_tested::<NONE, true>(interp, row, x0, x1),
            (_, false) => self.span_tested::<ANY, false>(interp, row, x0, x1),
            (_, true) => self.span_tested::<ANY, true>(interp, row, x0, x1),
        }
    }

    /// A span in groups of [`LANES`], or of [`WIDE_LANES`] when it is long and AVX2 is there.
    #[inline(always)]
    fn span_tested<const TEST: u8, const BOTTOM: bool>(&mut self, interp: &Interpolants, row: i32, x0: i32, x1: i32) {
        let prim = PrimitiveTerms::writes_of(self.ops);
        if x1 - x0 >= WIDE_SPAN && has_avx2() {
            // SAFETY: the CPU has AVX2.
            unsafe { self.span_avx2::<TEST, BOTTOM>(interp, prim, row, x0, x1) }
        } else {
            self.span_lanes::<TEST, false, BOTTOM, LANES, false>(interp, prim, row, x0, x1)
        }
    }

    #[target_feature(enable = "avx2")]
    #[cfg(target_arch = "x86_64")]
    unsafe fn span_avx2<const TEST: u8, const BOTTOM: bool>(&mut self, interp: &Interpolants, prim: PrimitiveTerms, row: i32, x0: i32, x1: i32) {
        self.span_lanes::<TEST, false, BOTTOM, WIDE_LANES, false>(interp, prim, row, x0, x1)
    }

    #[cfg(not(target_arch = "x86_64"))]
    unsafe fn span_avx2<const TEST: u8, const BOTTOM: bool>(&mut self, interp: &Interpolants, prim: PrimitiveTerms, row: i32, x0: i32, x1: i32) {
        self.span_lanes::<TEST, false, BOTTOM, WIDE_LANES, false>(interp, prim, row, x0, x1)
    }

    #[inline(always)]
    fn span_lanes<const TEST: u8, const FLAT: bool, const BOTTOM: bool, const L: usize, const FRESH: bool>(&mut self, interp: &Interpolants, prim: PrimitiveTerms, row: i32, x0: i32, x1: i32) {
        let quad_y = (row & !1) as f32;
        let rows = RowTerms { quad_y, prim, height: self.target.height };
        let row_start = self.target.row_start(row);
        if !self.target.holds_row(row_start) {
            return;
        }
        // Groups of lanes start at even x (see `quad_x_lanes`); pixels of a group outside
        // x0..x1 are masked off.
        let mut x = x0 & !1;
        while x < x1 {
            let first = (x0 - x).max(0) as usize;
            let end = ((x1 - x) as usize).min(L);
            let idx = row_start + x as usize;
            let queued_pixel = |k: usize| idx as u32 + k as u32;
            let (below_end, below_first) = (&LANES_BELOW[end], &LANES_BELOW[first]);
            let mut live = [0; L];
            for (k, l) in live.iter_mut().enumerate() {
                *l = below_end[k] & !below_first[k];
            }
            let quad_x = quad_x_lanes(x);
            let at = |plane: &Plane| plane.lanes_at::<BOTTOM, L>(x, &quad_x, plane.row_term(rows.quad_y));
            let place = Place::Row { x, row };
            if x as usize + L <= self.target.width {
                // The whole group is in the row: masked-off pixels are loaded and stored back
                // unchanged (they are in the same row, so no other thread owns them).
                let (depth, color) = self.target.group::<L>(idx);
                shade_group::<S, TEST, FLAT, L, FRESH>(self.shader, interp, at, place, &rows, live, depth, color, (&mut self.queue, queued_pixel));
            } else {
                let mut depth = [0; L];
                let mut color = [[0; 4]; L];
                for k in first..end {
                    depth[k] = self.target.depth[idx + k];
                    if !queued::<S, FLAT>() {
                        color[k] = self.target.color[idx + k];
                    }
                }
                shade_group::<S, TEST, FLAT, L, FRESH>(self.shader, interp, at, place, &rows, live, &mut depth, &mut color, (&mut self.queue, queued_pixel));
                for k in first..end {
                    self.target.depth[idx + k] = depth[k];
                    if !queued::<S, FLAT>() {
                        self.target.color[idx + k] = color[k];
                    }
                }
            }
            if queued::<S, FLAT>() {
                self.shade_queued(false);
            }
            x += L as i32;
        }
    }

    /// Shades one pixel if it is inside the clip rectangle.
    #[inline]
    pub fn pixel(&mut self, interp: &Interpolants, x: i32, row: i32) {
        if self.clip.contains(x, row) {
            self.span(interp, row, x, x + 1);
        }
    }

    /// The primitive's [`PrimitiveTerms`]. A flat colour is written at once, so the fragments
    /// queued before it are written first.
    #[inline(always)]
    fn primitive_terms(&mut self, interp: &Interpolants) -> PrimitiveTerms {
        self.primitive_terms_with(PrimitiveTerms::writes_of(self.ops), interp)
    }

    /// [`FragmentSink::primitive_terms`] with the writes of the sink's fragment operations.
    #[inline(always)]
    fn primitive_terms_with(&mut self, writes: PrimitiveTerms, interp: &Interpolants) -> PrimitiveTerms {
        let prim = PrimitiveTerms { flat_color: flat_color(self.shader, interp), ..writes };
        if S::QUEUED && prim.flat_color.is_some() {
            self.finish();
        }
        prim
    }

    /// Shades and writes every fragment still queued: before the target's colours are used
    /// any other way.
    pub fn finish(&mut self) {
        if S::QUEUED {
            self.shade_queued(true);
        }
        if let Some(counter) = self.samples {
            counter.add(std::mem::take(&mut self.samples_passed));
        }
    }

    /// Shades the queue's full blocks and writes their colours when another group might not
    /// fit, or, when `partial`, every queued fragment. The shading is a call of its own,
    /// compiled once (not inlined into every span loop).
    #[inline(always)]
    fn shade_queued(&mut self, partial: bool) {
        if !(partial || self.queue.is_nearly_full()) {
            return;
        }
        if has_avx2() {
            // SAFETY: the CPU has AVX2.
            unsafe { self.shade_queued_avx2(partial) }
        } else {
            self.shade_queued_plain(partial)
        }
    }

    #[inline(never)]
    #[cfg_attr(target_arch = "x86_64", target_feature(enable = "avx2"))]
    unsafe fn shade_queued_avx2(&mut self, partial: bool) {
        self.shade_blocks::<BLOCK>(partial)
    }

    /// Without AVX2, each block in groups of 4 lanes (8-lane groups use AVX2 instructions).
    #[inline(never)]
    fn shade_queued_plain(&mut self, partial: bool) {
        self.shade_blocks::<LANES>(partial)
    }

    /// The queue's blocks shaded in groups of `L` lanes, each branch with the set of varyings
    /// read as a constant (as in [`shaded_colors`]).
    #[inline(always)]
    fn shade_blocks<const L: usize>(&mut self, partial: bool) {
        if reads_fewer(self.shader) {
            self.shade_blocks_reading::<L>(partial, S::FEWER_READS)
        } else {
            self.shade_blocks_reading::<L>(partial, !0)
        }
    }

    #[inline(always)]
    fn shade_blocks_reading<const L: usize>(&mut self, partial: bool, read: u64) {
        let write = PrimitiveTerms::writes_of(self.ops).color_write;
        let n = S::READS.min(MAX_VARYINGS);
        let (width, first_row, height) = (self.target.width, self.target.first_row, self.target.height);
        let mut blocks = ShadeBlocks::<S, L> { shader: self.shader, color: &mut *self.target.color, write, varyings_read: n, width, first_row, height };
        self.queue.shade(partial, n, read, &mut blocks);
    }
}

/// Shades the queue's blocks in groups of `L` lanes and writes their colours (as the span
/// loops do, through the colour mask `write`).
struct ShadeBlocks<'s, S: FragmentShader, const L: usize> {
    shader: &'s S,
    color: &'s mut [[u8; 4]],
    write: u32,
    varyings_read: usize,
    /// Where the target's pixels are (for the fragments' window positions): its width, its
    /// first row and the framebuffer's height.
    width: usize,
    first_row: usize,
    height: usize,
}

impl<S: FragmentShader, const L: usize> BlockShader for ShadeBlocks<'_, S, L> {
    #[inline(always)]
    fn shade(&mut self, varyings: &[Lanes<BLOCK>; MAX_VARYINGS], pixels: &[u32; BLOCK], count: usize) {
        for part in 0..BLOCK / L {
            let mut rgba = [[0.0f32; L]; 4];
            let place = Place::Pixels { pixels: std::array::from_fn(|k| pixels[part * L + k]), width: self.width, first_row: self.first_row };
            let (shader, read, height) = (self.shader, self.varyings_read, self.height);
            let shade = |varyings: &[Lanes<L>; MAX_VARYINGS], rgba: &mut [Lanes<L>; 4]| shader.shade::<L>(varyings, &Fragments::for_shader::<S>(read, place, None, height), rgba);
            if L == BLOCK {
                shade(same_lanes(varyings), &mut rgba);
            } else {
                let varyings = varyings.map(|v| std::array::from_fn(|k| v[part * L + k]));
                shade(&varyings, &mut rgba);
            }
            let packed = packed_colors(&rgba);
            let pixels = &pixels[part * L..];
            // All L lanes but in a run's last block: a loop of constant length.
            let lanes = if part * L + L <= count { L } else { count.saturating_sub(part * L) };
            // Without a colour mask (as good as always) the old colours are not read.
            let unmasked = self.write == !0;
            let block: &[u32; L] = pixels[..L].try_into().expect("L pixels");
            let last = simd::largest_lane(block) as usize;
            if unmasked && lanes == L && last < self.color.len() {
                // One bounds check for the block rather than one a lane; in lane order, as
                // below (two fragments of a block may be at one pixel: the later one wins).
                for (&pixel, &new) in pixels[..L].iter().zip(&packed) {
                    // SAFETY: every index is at most `last`, inside `color`.
                    unsafe { *self.color.get_unchecked_mut(pixel as usize) = new.to_le_bytes() };
                }
                continue;
            }
            for k in 0..lanes {
                if let Some(pixel) = self.color.get_mut(pixels[k] as usize) {
                    let new = if unmasked { packed[k] } else { (packed[k] & self.write) | (u32::from_le_bytes(*pixel) & !self.write) };
                    *pixel = new.to_le_bytes();
                }
            }
        }
    }
}

/// The varyings the fast path interpolates: the shader's fixed count (a constant once the
/// span loop is compiled for it) or the primitive's. Planes past the primitive's count are
/// zero, so the values past it are what they were before interpolation (0, or 0 / w, which the
/// colour conversion also turns into 0).
#[inline(always)]
fn varyings_read<S: FragmentShader>(interp: &Interpolants) -> usize {
    if S::READS > 0 { S::READS.min(MAX_VARYINGS) } else { interp.count }
}

/// Whether `shader` reads only [`FragmentShader::FEWER_READS`] (false, and folded away, for
/// shaders without a smaller set).
#[inline(always)]
pub(crate) fn reads_fewer<S: FragmentShader>(shader: &S) -> bool {
    S::FEWER_READS != !0 && shader.reads_fewer()
}

/// The varyings from the first to the last of the set `read` that lie below `count`.
#[inline(always)]
pub(crate) fn read_range(read: u64, count: usize) -> std::ops::Range<usize> {
    read.trailing_zeros() as usize..count.min(64 - read.leading_zeros() as usize)
}

/// The varyings whose planes a primitive's set-up computes and the span loops read: the
/// shader's own (see [`FragmentShader::FEWER_READS`]), the fog coordinate, which the fog
/// stage reads, and those of a smooth primitive's coverage.
#[inline(always)]
pub(crate) fn planes_read<S: FragmentShader>(shader: &S, ops: &FragmentOps) -> u64 {
    if reads_fewer(shader) {
        let fog = ops.fog.map_or(0, |fog| 1u64.checked_shl(fog.coord_varying as u32).unwrap_or(0));
        S::FEWER_READS | fog | ops.coverage.map_or(0, |c| c.read_mask())
    } else {
        !0
    }
}

/// Depth tests, shades and writes the lanes whose `live` mask is set; `at` gives a plane's
/// values at the lanes, which are the pixels of `place`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn shade_group<S: FragmentShader, const TEST: u8, const FLAT: bool, const L: usize, const FRESH: bool>(
    shader: &S,
    interp: &Interpolants,
    at: impl Fn(&Plane) -> Lanes<L>,
    place: Place<L>,
    rows: &RowTerms,
    live: [u32; L],
    depth: &mut [u32; L],
    color: &mut [[u8; 4]; L],
    (queue, pixel): (&mut FragmentQueue, impl Fn(usize) -> u32),
) -> bool {
    // `FRESH` (the walk over a small primitive's spans): read the primitive's planes and the
    // shader's state afresh for every group. Left to itself the compiler computes what every
    // group of the primitive shares (each plane's coefficients spread over the lanes, the
    // shader's constants) once, before the first span, and keeps it on the stack, which costs
    // a small triangle more than its one or two groups would pay to compute it (most of all
    // under per-pixel lighting, docs/performance.md). A long span's loop keeps it, and so
    // does a flat colour (which is all that a flat group reads).
    let (shader, interp) = if FRESH && !FLAT { (reread(shader), reread(interp)) } else { (shader, interp) };
    let mut pass = live;
    let tested = match TEST {
        depth_code::NONE => false,
        depth_code::ANY => rows.prim.depth_test != depth_code::NONE,
        _ => true,
    };
    if tested {
        let z = depth_lanes(&at(&interp.z));
        depth_test_lanes::<TEST, L>(rows.prim.depth_test, &z, depth, &mut pass);
        if pass.iter().fold(0, |any, p| any | p) == 0 {
            return false;
        }
        if rows.prim.depth_write {
            for k in 0..L {
                depth[k] = (z[k] & pass[k]) | (depth[k] & !pass[k]);
            }
        }
    }
    if queued::<S, FLAT>() {
        // Shaded later, a block at a time (see `fragment_queue.rs`): `color` is left alone.
        queue_fragments(shader, interp, &at, &pass, queue, pixel);
        return true;
    }
    let packed = if FLAT { [rows.prim.flat_color.unwrap_or(0); L] } else { shaded_colors::<S, L>(shader, interp, &at, place, rows.height) };
    let write = rows.prim.color_write;
    for k in 0..L {
        let new = packed[k];
        let old = u32::from_le_bytes(color[k]);
        let keep = !(pass[k] & write);
        color[k] = ((new & !keep) | (old & keep)).to_le_bytes();
    }
    true
}

/// `r`, as a pointer the compiler cannot see through: what is read through it is read where
/// the reading is written, never moved ahead of the loop it is in.
#[inline(always)]
#[cfg_attr(not(target_arch = "x86_64"), allow(unused_mut))]
// The block reads nothing through the pointer: it only hides where the pointer comes from.
#[allow(clippy::pointers_in_nomem_asm_block)]
fn reread<T>(r: &T) -> &T {
    let mut p = r as *const T;
    #[cfg(target_arch = "x86_64")]
    // SAFETY: an empty instruction sequence that hands the pointer back unchanged (not `pure`,
    // so that it is not hoisted out of the loop either).
    unsafe {
        std::arch::asm!("/* {0} */", inout(reg) p, options(nomem, nostack, preserves_flags));
    }
    // SAFETY: `p` is `r`.
    unsafe { &*p }
}

/// The packed colours the shader gives the lanes (whose plane values `at` gives), the pixels of
/// `place` in a framebuffer `height` rows high.
#[inline(always)]
fn shaded_colors<S: FragmentShader, const L: usize>(shader: &S, interp: &Interpolants, at: &impl Fn(&Plane) -> Lanes<L>, place: Place<L>, height: usize) -> [u32; L] {
    let n = varyings_read::<S>(interp);
    // Varyings past `n`, and those the shader does not read, stay zero. Declared here, per
    // group, so that the compiler sees every use: with a shader's fixed count the array
    // becomes registers and is never cleared.
    let mut values = [[0.0f32; L]; MAX_VARYINGS];
    // Each branch with its set as a constant (chosen into a variable, the set made the loop
    // a loop, with the values in memory).
    if reads_fewer(shader) {
        interpolate_varyings(&mut values, interp, at, n, S::FEWER_READS)
    } else {
        interpolate_varyings(&mut values, interp, at, n, !0)
    }
    let mut rgba = [[0.0f32; L]; 4];
    shader.shade::<L>(&values, &Fragments::for_shader::<S>(n, place, Some(interp), height), &mut rgba);
    packed_colors(&rgba)
}

/// A block's varyings as `L` lanes, which they are: called only where `L` is [`BLOCK`].
#[inline(always)]
fn same_lanes<const L: usize>(v: &[Lanes<BLOCK>; MAX_VARYINGS]) -> &[Lanes<L>; MAX_VARYINGS] {
    assert!(L == BLOCK);
    // SAFETY: the same type, as `L == BLOCK`.
    unsafe { &*(v as *const [Lanes<BLOCK>; MAX_VARYINGS]).cast::<[Lanes<L>; MAX_VARYINGS]>() }
}

/// Whether the span loops queue fragments for [`FragmentSink::shade_queued`] rather than shade
/// them: for a [`FragmentShader::QUEUED`] shader, except in the loops for a flat colour (which
/// shade nothing).
#[inline(always)]
const fn queued<S: FragmentShader, const FLAT: bool>() -> bool {
    S::QUEUED && !FLAT
}

/// Queues the lanes that `pass` (see [`shade_group`]), with the varyings the shader reads,
/// interpolated as [`shaded_colors`] does.
#[inline(always)]
fn queue_fragments<S: FragmentShader, const L: usize>(
    shader: &S,
    interp: &Interpolants,
    at: &impl Fn(&Plane) -> Lanes<L>,
    pass: &[u32; L],
    queue: &mut FragmentQueue,
    pixel: impl Fn(usize) -> u32,
) {
    const { assert!(!S::QUEUED || S::READS > 0, "a queued shader reads a fixed count of varyings") };
    const { assert!(!S::QUEUED || !S::READS_DERIVATIVES, "a queued fragment's quad is gone") };
    let n = varyings_read::<S>(interp);
    let mut values = [[0.0f32; L]; MAX_VARYINGS];
    if reads_fewer(shader) {
        interpolate_varyings(&mut values, interp, at, n, S::FEWER_READS);
        queue.push(&values, n, S::FEWER_READS, pass, pixel);
    } else {
        interpolate_varyings(&mut values, interp, at, n, !0);
        queue.push(&values, n, !0, pass, pixel);
    }
}

/// Sets `values[i]` to varying `i`'s value at the lanes (divided by the interpolated 1/w for
/// perspective-correct primitives) for the varyings `i < n` in the set `read`, which must be a
/// constant where this is inlined: the loop runs from its first varying to its last, so that
/// it unrolls.
#[inline(always)]
fn interpolate_varyings<const L: usize>(values: &mut [Lanes<L>; MAX_VARYINGS], interp: &Interpolants, at: &impl Fn(&Plane) -> Lanes<L>, n: usize, read: u64) {
    let reads = |i: usize| read & (1 << i) != 0;
    if interp.perspective {
        let w = at(&interp.w);
        for i in read_range(read, n) {
            if reads(i) {
                let v = at(&interp.varyings[i]);
                for k in 0..L {
                    values[i][k] = v[k] / w[k];
                }
            }
        }
    } else {
        for i in read_range(read, n) {
            if reads(i) {
                values[i] = at(&interp.varyings[i]);
            }
        }
    }
}

/// What is the same for a whole primitive, looked up once rather than per span or group: the
/// writes the fragment operations allow, and the colour of every fragment when it is constant.
#[derive(Clone, Copy)]
struct PrimitiveTerms {
    /// The bytes of an RGBA pixel glColorMask lets through.
    color_write: u32,
    depth_write: bool,
    /// The depth comparison ([`depth_code`]), for the loops compiled for any.
    depth_test: u8,
    /// The packed colour of every fragment, for constant varyings (flat shading; see
    /// [`flat_color`]): the span loops for `FLAT` use it instead of shading.
    flat_color: Option<u32>,
}

impl PrimitiveTerms {
    /// The writes only (no flat colour), for span loops that shade every fragment.
    #[inline(always)]
    fn writes_of(ops: &FragmentOps) -> PrimitiveTerms {
        let color_write = u32::from_le_bytes(ops.color_mask.map(|on| if on { 0xFF } else { 0 }));
        PrimitiveTerms { color_write, depth_write: ops.depth_write, depth_test: depth_code(ops.depth_test), flat_color: None }
    }
}

/// Whether a primitive's fragments can all have one colour from this shader ([`flat_color`]):
/// the span loops for flat colours are compiled only for such shaders.
const fn may_be_flat<S: FragmentShader>() -> bool {
    !S::READS_POSITION && !S::READS_DERIVATIVES
}

/// The packed colour of every fragment when the varyings the shader reads are constant: not
/// divided by w, and planes whose slopes are +0 exactly. Every lane's value is then
/// `(a0 + 0) + 0` (its column and quad row are at least 0, so `dadx * quad_x` and the row term
/// are +0, and adding `dadx` or `dady` again changes nothing), so one group shaded here gives
/// the colour each group would compute, bit for bit.
#[inline(always)]
fn flat_color<S: FragmentShader>(shader: &S, interp: &Interpolants) -> Option<u32> {
    let n = varyings_read::<S>(interp);
    let constant = |p: &Plane| p.dadx.to_bits() == 0 && p.dady.to_bits() == 0;
    if !may_be_flat::<S>() || interp.perspective || !interp.varyings[..n].iter().all(constant) {
        return None;
    }
    #[cfg(test)]
    if SHADE_FLAT.load(std::sync::atomic::Ordering::Relaxed) {
        return None;
    }
    let mut values = [[0.0f32; LANES]; MAX_VARYINGS];
    for (lanes, plane) in values.iter_mut().zip(&interp.varyings[..n]) {
        *lanes = [(plane.a0 + 0.0) + 0.0; LANES];
    }
    let mut rgba = [[0.0f32; LANES]; 4];
    // Nothing here reads the place (see above): any will do.
    let fragments = Fragments::new(n, Place::Row { x: 0, row: 0 }, None, 1);
    shader.shade::<LANES>(&values, &fragments, &mut rgba);
    Some(packed_colors(&rgba)[0])
}

/// What is the same along a row: its quad row and the writes allowed.
struct RowTerms {
    /// The y of the row's quads, whose product with a plane's `dady` is its quad-row term
    /// (computed where it is used: the compiler keeps it out of the loop over long spans).
    quad_y: f32,
    prim: PrimitiveTerms,
    /// The framebuffer's rows (for the fragments' window positions).
    height: usize,
}

#[cfg(test)]
mod simd_tests {
    //! The SIMD lanes against the scalar ones, bit for bit, on values that probe every rule:
    //! signed zeros, NaN, infinities, huge and tiny numbers, channel and depth boundaries.
    use super::*;

    /// Small pseudo-random floats of every magnitude and sign, and the special values.
    fn samples() -> Vec<f32> {
        let mut out = vec![0.0, -0.0, 1.0, -1.0, 0.5, 1.0 / 255.0, 0.5 / 255.0, 254.5 / 255.0, f32::NAN, f32::INFINITY, -f32::INFINITY, f32::MAX, f32::MIN_POSITIVE, 1e-40, 16777215.0, 1.0 - f32::EPSILON];
        let mut state = 0x2545_f491u32;
        for _ in 0..4000 {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            let magnitude = ((state >> 8) % 40) as i32 - 20;
            let unit = (state & 0xFF) as f32 / 255.0 - 0.5;
            out.push(unit * 2f32.powi(magnitude));
        }
        out
    }

    fn lanes<const L: usize>(values: &[f32], at: usize) -> Lanes<L> {
        std::array::from_fn(|k| values[(at + k * 7) % values.len()])
    }

    fn same_bits<const L: usize>(a: &Lanes<L>, b: &Lanes<L>) -> bool {
        a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
    }

    fn check<const L: usize>() {
        let values = samples();
        for at in 0..values.len() {
            let v = lanes::<L>(&values, at);
            let w = lanes::<L>(&values, at + 3);
            // Every fourth plane of signed zeros only: a sum of them keeps its sign only if
            // nothing adds +0 to it (which is why the odd lanes select rather than add 0).
            let zero = |k: usize| if (at >> k) & 1 == 1 { -0.0 } else { 0.0 };
            let plane = if at % 4 == 0 { Plane { a0: zero(2), dadx: zero(3), dady: zero(4) } } else { Plane { a0: v[0], dadx: v[1 % L], dady: w[2 % L] } };
            let x = if at % 4 == 0 { 0 } else { ((at as i32 * 37) % 4000 - 2000) & !1 };
            let quad_x = quad_x_lanes::<L>(x);
            let row_term = plane.row_term(if at % 4 == 0 { zero(5) } else { w[3 % L] });
            let simd = simd::plane_lanes::<false, L>(&plane, x, row_term).expect("a SIMD version");
            assert!(same_bits(&simd, &plane.lanes::<false, L>(&quad_x, row_term)), "plane {plane:?} at {x}");
            let simd = simd::plane_lanes::<true, L>(&plane, x, row_term).expect("a SIMD version");
            assert!(same_bits(&simd, &plane.lanes::<true, L>(&quad_x, row_term)), "bottom plane {plane:?} at {x}");
            assert_eq!(simd::depth_lanes(&v), Some(scalar_depth_lanes(&v)), "depth of {v:?}");
            let rgba = [v, w, lanes::<L>(&values, at + 5), lanes::<L>(&values, at + 11)];
            assert_eq!(simd::packed_colors(&rgba), Some(scalar_packed_colors(&rgba)), "colours {rgba:?}");
        }
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    fn sse2_lanes_equal_the_scalar_lanes() {
        check::<4>();
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    fn avx2_lanes_equal_the_scalar_lanes() {
        if std::arch::is_x86_feature_detected!("avx2") {
            check::<8>();
        } else {
            eprintln!("no AVX2 on this CPU: the 8-lane path is never taken here");
        }
    }
}
