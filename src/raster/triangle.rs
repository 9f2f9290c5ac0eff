//! Triangle setup and scan conversion, in raster space (see `planes.rs`), following softpipe's
//! arithmetic step by step so that coverage and interpolated values agree to the bit.
//!
//! The triangle is split at its middle vertex (in y) into two halves. Each covered raster row
//! is the run of pixel centres between the left and the right edge: a row is covered when
//! `y_top <= centre < y_bottom`, a pixel when `x_left < centre <= x_right` (so in GL's
//! upward window coordinates the top and right edges are in, the bottom and left edges out).
//! Both tests are done the way softpipe does them in f32, which makes shared edges watertight:
//! the two triangles on either side of an edge compute the same edge crossing for each row.

use super::fragment_loop::{planes_read, read_range, FragmentSink, QuadRowVisitor, RasterClip, RowSpan, SpanVisitor, Spans, TALL_ROWS};
use super::planes::{Interpolants, Plane};
use super::simd;
use super::{FragmentShader, Shading, MAX_VARYINGS};

/// A vertex in raster space. `repr(C)` so that x and y can be loaded as a pair.
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub(crate) struct RasterPoint<'a> {
    pub x: f32,
    pub y: f32,
    pub z: f32,
    /// 1 / clip w.
    pub w: f32,
    /// At least the primitive's varying count.
    pub varyings: &'a [f32],
}

/// From 2^23 up every f32 is a whole number.
const WHOLE_FROM: f32 = 8_388_608.0;

/// `f32::ceil` without its libm call (x86_64's baseline has no rounding instruction) and
/// without branches (the rasterizer's coordinates round either way at random): the same result
/// for every input, the sign of zero included.
#[inline(always)]
pub(crate) fn ceil(x: f32) -> f32 {
    // Clamped into [-2^23, 2^23] (NaN to the low end) so that the truncation is defined; the
    // values that clamps change are whole, infinite or NaN, and are their own ceiling.
    let inside = if x > -WHOLE_FROM { x } else { -WHOLE_FROM };
    let inside = if inside < WHOLE_FROM { inside } else { WHOLE_FROM };
    // SAFETY: |inside| <= 2^23, which an i32 holds.
    let truncated = unsafe { inside.to_int_unchecked::<i32>() } as f32;
    let up = truncated + if truncated < inside { 1.0 } else { 0.0 };
    // A negative x has a ceiling <= 0, so its sign bit is right, and makes (-1, 0] round to -0.
    let up = f32::from_bits(up.to_bits() | (x.to_bits() & 0x8000_0000));
    if x.abs() < WHOLE_FROM { up } else { x }
}

/// Pixel centres are at half-integers (GL's convention).
const PIXEL_OFFSET: f32 = 0.5;

/// One edge of the triangle, walked from its upper end downwards one raster row at a time.
#[derive(Clone, Copy, Debug, Default)]
struct Edge {
    dx: f32,
    dy: f32,
    /// x step per row.
    dxdy: f32,
    /// x + PIXEL_OFFSET where the edge crosses the centre line of its first row.
    start_x: f32,
    /// That first row, as a float (an integer value).
    start_y: f32,
    /// How many rows the edge spans.
    rows: i32,
}

impl Edge {
    fn between(a: &RasterPoint, b: &RasterPoint) -> Edge {
        Edge { dx: b.x - a.x, dy: b.y - a.y, ..Edge::default() }
    }

    /// Positions the edge at the first row centre at or below `top_y` (`start_y`, its ceiling:
    /// shared by the two edges from the top vertex), spanning the rows whose centres lie above
    /// `bottom_y` (both already shifted by the pixel offset).
    #[inline(always)]
    fn start(&mut self, top_x: f32, top_y: f32, start_y: f32, bottom_y: f32) {
        self.start_y = start_y;
        self.rows = ceil(bottom_y - self.start_y) as i32;
        self.dxdy = if self.dy != 0.0 { self.dx / self.dy } else { 0.0 };
        self.start_x = top_x + (self.start_y - top_y) * self.dxdy;
    }

    /// The edge as a half's spans walk it from its first row.
    fn walk(&self) -> Walk {
        Walk { start_x: self.start_x, dxdy: self.dxdy, first_row: self.start_y as i32 }
    }

    /// Moves the start past `rows` rows, for the long edge when the second half begins.
    fn advance(&mut self, rows: i32) {
        self.start_x += rows as f32 * self.dxdy;
        self.start_y += rows as f32;
    }
}

/// An edge as a half's spans walk it, from its first row down.
#[derive(Clone, Copy, Debug, Default)]
struct Walk {
    /// x + PIXEL_OFFSET where the edge crosses the centre line of its first row.
    start_x: f32,
    /// x step per row.
    dxdy: f32,
    /// That first row (its float value converted as `as i32` does).
    first_row: i32,
}

impl Walk {
    /// The first pixel column to the right of the edge crossing in row `i` of the edge, for
    /// clipping to columns in `0..2^31 - 128`. Truncated as softpipe's conversion does; values
    /// outside i32 (and NaN) are first clamped to its ends (NaN to the low one): a cheaper
    /// conversion than the saturating `as i32` (which turns NaN into 0) that clips to the same
    /// span, because a left column at or below 0 and a right one at or below 0 clip alike.
    #[inline(always)]
    fn column(&self, i: i32) -> i32 {
        let x = (self.start_x + i as f32 * self.dxdy).max(-2_147_483_648.0).min(2_147_483_520.0);
        // SAFETY: clamped into i32 (2^31 - 128 is the largest f32 below 2^31); `max` returns
        // the bound for NaN.
        unsafe { x.to_int_unchecked::<i32>() }
    }
}

/// Which pixels a triangle covers: its two halves (top, then bottom), each a left and a right
/// edge and a number of rows.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Coverage {
    halves: [(Walk, Walk, i32); 2],
}

/// What a plane through three values at the sorted vertices needs of the triangle.
#[derive(Debug)]
pub(crate) struct PlaneGeometry {
    pub bot_dx: f32,
    pub bot_dy: f32,
    pub maj_dx: f32,
    pub maj_dy: f32,
    pub one_over_area: f32,
    /// The top vertex's position, less the pixel offset.
    pub x0: f32,
    pub y0: f32,
}

impl PlaneGeometry {
    /// The plane through three values at the sorted vertices (top, middle, bottom).
    /// `simd::planes_through` computes four at once, operation for operation the same.
    pub(crate) fn plane_through(&self, values: [f32; 3]) -> Plane {
        let bot_da = values[1] - values[0];
        let maj_da = values[2] - values[0];
        let a = self.bot_dy * maj_da - bot_da * self.maj_dy;
        let b = self.maj_dx * bot_da - maj_da * self.bot_dx;
        let dadx = a * self.one_over_area;
        let dady = b * self.one_over_area;
        let a0 = values[0] - (dadx * self.x0 + dady * self.y0);
        Plane { a0, dadx, dady }
    }
}

struct SortedEdges {
    /// Top to middle vertex.
    bot: Edge,
    /// Top to bottom vertex (the long edge).
    maj: Edge,
    /// Middle to bottom vertex.
    top: Edge,
    one_over_area: f32,
}

/// Orders the vertices by raster y, with softpipe's tie-breaking (it decides which edge is the
/// long one, and so the rounding of everything after).
fn sort_by_y<'v, 'a>(v: &'v [RasterPoint<'a>; 3]) -> [&'v RasterPoint<'a>; 3] {
    let (y0, y1, y2) = (v[0].y, v[1].y, v[2].y);
    let [a, b, c] = if y0 <= y1 {
        if y1 <= y2 {
            [0, 1, 2]
        } else if y2 <= y0 {
            [2, 0, 1]
        } else {
            [0, 2, 1]
        }
    } else if y0 <= y2 {
        [1, 0, 2]
    } else if y2 <= y1 {
        [2, 1, 0]
    } else {
        [1, 2, 0]
    };
    [&v[a], &v[b], &v[c]]
}

/// Fills a triangle: the covered pixels inside `sink.clip`, shaded. Either winding is
/// accepted. Splitting the framebuffer into clip rectangles and drawing each gives the same
/// pixels as drawing once. Nothing is drawn for a zero or non-finite area. The triangle is set
/// up into `batch` and drawn when that is flushed (or fills).
#[inline(always)]
pub(crate) fn draw_triangle<S: FragmentShader>(v: &[RasterPoint; 3], shading: Shading, varying_count: usize, sink: &mut FragmentSink<S>, batch: &mut TriangleBatch) {
    if sink.clip.is_empty() {
        return;
    }
    draw_sorted::<S, false>(&sort_by_y(v), v, shading, varying_count, sink, batch);
}

/// [`draw_triangle`] for a triangle binned by its rows, that may lie wholly outside the clip
/// rectangle's (as in a band it was binned into for a neighbouring row): one whose rows all
/// lie a pixel or more outside is skipped once its vertices are sorted, before any setup.
/// `AVX2`: the caller is compiled for a CPU with AVX2 (and so SSE4.1: see [`sse2::Setup::new`]). The
/// caller makes sure `sink.clip` is not empty (an empty one draws nothing, after the set-up).
#[inline(always)]
pub(crate) fn draw_binned_triangle<S: FragmentShader, const AVX2: bool>(v: &[RasterPoint; 3], shading: Shading, varying_count: usize, sink: &mut FragmentSink<S>, batch: &mut TriangleBatch) {
    let clip = sink.clip;
    let p = sort_by_y(v);
    // NaNs compare false and go on to the setup, which rejects them.
    if p[2].y + 1.0 < clip.min_y as f32 || p[0].y - 1.0 > clip.max_y as f32 {
        return;
    }
    draw_sorted::<S, AVX2>(&p, v, shading, varying_count, sink, batch);
}

/// How many set-up triangles a [`TriangleBatch`] holds: large enough that the walk's set-up is
/// paid once for many small triangles, now that a band's runs of one state no longer end at
/// every change of facing (docs/performance.md has the measurements).
const BATCH: usize = 16;

/// Triangles set up but not yet walked, walked together by one call (whose set-up, saving
/// registers and loading what the sink's loops keep, is then paid once for them all rather
/// than once for each small triangle). Their order is kept, and [`TriangleBatch::flush`] must
/// walk them before anything else draws into the same pixels.
///
/// The planes are made once, with the batch, and each triangle sets up in place only those it
/// interpolates: the span loops read no others (see [`set_interpolants`]), so a triangle costs
/// what its varyings need, not the room for [`MAX_VARYINGS`] planes.
pub(crate) struct TriangleBatch {
    items: [(Interpolants, SetUpCoverage); BATCH],
    /// Items `..len` are the triangles held.
    len: usize,
}

impl TriangleBatch {
    pub(crate) fn new() -> Self {
        TriangleBatch { items: [(Interpolants::empty(), SetUpCoverage::default()); BATCH], len: 0 }
    }

    /// Walks the triangles held, in order, and empties the batch.
    #[inline]
    pub(crate) fn flush<S: FragmentShader>(&mut self, sink: &mut FragmentSink<S>) {
        if self.len == 0 {
            return;
        }
        sink.spans_batch(&self.items[..self.len]);
        self.len = 0;
    }

    /// The next item's planes, to set up in place, its coverage `coverage`; `commit` keeps it.
    #[inline(always)]
    fn next(&mut self, coverage: &SetUpCoverage) -> Option<&mut Interpolants> {
        let item = self.items.get_mut(self.len)?;
        item.1 = *coverage;
        Some(&mut item.0)
    }

    /// Keeps the item [`TriangleBatch::next`] gave; walks the batch once it is full.
    #[inline(always)]
    fn commit<S: FragmentShader>(&mut self, sink: &mut FragmentSink<S>) {
        self.len += 1;
        if self.len == BATCH {
            self.flush(sink);
        }
    }
}

/// Draws the triangle `v` with its vertices `p` sorted by [`sort_by_y`].
#[inline(always)]
fn draw_sorted<S: FragmentShader, const AVX2: bool>(p: &[&RasterPoint; 3], v: &[RasterPoint; 3], shading: Shading, varying_count: usize, sink: &mut FragmentSink<S>, batch: &mut TriangleBatch) {
    let clip = sink.clip;
    // Tiny triangles often cover no pixel centre, and a triangle binned into two bands often
    // has no row in the other: neither needs its planes (nor its coverage stored).
    #[cfg(target_arch = "x86_64")]
    {
        // Sorted, so the middle y lies between (or is NaN, which makes the area NaN).
        if p[0].y > -SIMD_SETUP_REACH && p[2].y < SIMD_SETUP_REACH {
            // SAFETY: SSE2 is part of x86_64, y is inside the reach, and the caller asks for
            // `AVX2` only where the CPU has it.
            unsafe {
                let Some(setup) = sse2::Setup::new::<AVX2>(p) else { return };
                if let Some((geometry, coverage)) = finish_with_a_span::<AVX2>(&setup, p, clip) {
                    draw_spans(p, v, &geometry, &coverage, shading, varying_count, sink, batch);
                }
            }
            return;
        }
    }
    let Some((geometry, coverage)) = scalar_setup(p) else { return };
    if coverage.any_span(clip) {
        draw_spans(p, v, &geometry, &SetUpCoverage { coverage, first: None }, shading, varying_count, sink, batch);
    }
}

/// The planes' geometry and the coverage of a set-up triangle with a span inside `clip`, or
/// `None` when it has none there. With `AVX2` the first rows' spans are worked out here, for
/// the span walk, and tell whether there are any (the rows after them are looked at only when
/// they have none).
///
/// # Safety
/// The CPU has AVX2 when `AVX2`.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn finish_with_a_span<const AVX2: bool>(setup: &sse2::Setup, p: &[&RasterPoint; 3], clip: RasterClip) -> Option<(PlaneGeometry, SetUpCoverage)> {
    let rows = if AVX2 { setup.contiguous_rows(&clip) } else { None };
    let first = match rows {
        Some(rows) => {
            let block = avx2::row_block(&setup.half_edges(), rows.begin & !1, rows, clip);
            if block.quads == 0 && !(block.top + 8 < rows.end && setup.any_span(clip)) {
                return None;
            }
            Some((rows, block))
        }
        None if setup.any_span(clip) => None,
        None => return None,
    };
    let (geometry, coverage) = setup.finish(p);
    Some((geometry, SetUpCoverage { coverage, first }))
}

/// Interpolates over the triangle's spans.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn draw_spans<S: FragmentShader>(p: &[&RasterPoint; 3], v: &[RasterPoint; 3], geometry: &PlaneGeometry, coverage: &SetUpCoverage, shading: Shading, varying_count: usize, sink: &mut FragmentSink<S>, batch: &mut TriangleBatch) {
    // The varyings the shader reads: the others' planes are not needed.
    let read = planes_read(sink.shader, sink.ops);
    if let Some(interp) = batch.next(coverage) {
        set_interpolants(interp, p, geometry, v, shading, varying_count, read);
        batch.commit(sink);
    }
}

/// Below this |raster y| the SSE2 setup computes the same as [`scalar_setup`]: every row
/// number and row count it converts to an integer then lies well inside i32 (so that no
/// conversion saturates), and no y is NaN.
const SIMD_SETUP_REACH: f32 = 16_777_216.0;

/// The planes' geometry and the coverage of the triangle with sorted vertices `p`; `None` for
/// a zero or non-finite area; set up as `draw_sorted` does.
#[cfg(test)]
fn setup(p: &[&RasterPoint; 3]) -> Option<(PlaneGeometry, Coverage)> {
    #[cfg(target_arch = "x86_64")]
    {
        if p[0].y > -SIMD_SETUP_REACH && p[2].y < SIMD_SETUP_REACH {
            // SAFETY: SSE2 is part of x86_64, and y is inside the reach.
            return unsafe { sse2::Setup::new::<false>(p).map(|s| s.finish(p)) };
        }
    }
    scalar_setup(p)
}

/// The edges of the triangle with sorted vertices `p`, walked from their upper ends, and the
/// rows they bound, edge by edge; `None` for a zero or non-finite area.
#[inline(always)]
fn scalar_setup(p: &[&RasterPoint; 3]) -> Option<(PlaneGeometry, Coverage)> {
    let mut e = SortedEdges {
        bot: Edge::between(p[0], p[1]),
        maj: Edge::between(p[0], p[2]),
        top: Edge::between(p[1], p[2]),
        one_over_area: 0.0,
    };
    let area = e.maj.dx * e.bot.dy - e.bot.dx * e.maj.dy;
    e.one_over_area = 1.0 / area;
    if !e.one_over_area.is_finite() {
        return None;
    }
    let top_x = p[0].x + PIXEL_OFFSET;
    let mid_x = p[1].x + PIXEL_OFFSET;
    let top_y = p[0].y - PIXEL_OFFSET;
    let mid_y = p[1].y - PIXEL_OFFSET;
    let bottom_y = p[2].y - PIXEL_OFFSET;
    let (top_row, mid_row) = (ceil(top_y), ceil(mid_y));
    e.maj.start(top_x, top_y, top_row, bottom_y);
    e.top.start(mid_x, mid_y, mid_row, bottom_y);
    e.bot.start(top_x, top_y, top_row, mid_y);

    let first_rows = e.bot.rows;
    let mut maj_second = e.maj;
    maj_second.advance(first_rows);
    let (bot, maj, top, maj_second) = (e.bot.walk(), e.maj.walk(), e.top.walk(), maj_second.walk());
    // A negative area puts the long edge on the left.
    let halves = if e.one_over_area < 0.0 {
        [(maj, bot, e.bot.rows), (maj_second, top, e.top.rows)]
    } else {
        [(bot, maj, e.bot.rows), (top, maj_second, e.top.rows)]
    };
    let geometry = PlaneGeometry {
        bot_dx: e.bot.dx,
        bot_dy: e.bot.dy,
        maj_dx: e.maj.dx,
        maj_dy: e.maj.dy,
        one_over_area: e.one_over_area,
        x0: p[0].x - PIXEL_OFFSET,
        y0: top_y,
    };
    Some((geometry, Coverage { halves }))
}

/// [`scalar_setup`] with the edges in the lanes of SSE2 vectors, each lane doing exactly the
/// scalar version's IEEE operations in the same order (so the same bits); only the
/// conversions to integers differ, and agree for y inside [`SIMD_SETUP_REACH`].
#[cfg(target_arch = "x86_64")]
mod sse2 {
    use super::avx2::HalfEdges;
    use super::{ContiguousRows, Coverage, PlaneGeometry, RasterClip, RasterPoint, Walk, PIXEL_OFFSET, WHOLE_FROM};
    use std::arch::x86_64::*;

    /// The shuffle that takes lanes `a0`, `a1` of its first operand, then `b2`, `b3` of its
    /// second.
    const fn lanes(a0: i32, a1: i32, b2: i32, b3: i32) -> i32 {
        a0 | (a1 << 2) | (b2 << 4) | (b3 << 6)
    }

    /// `mask ? a : b`, lane by lane.
    #[inline(always)]
    unsafe fn select(mask: __m128, a: __m128, b: __m128) -> __m128 {
        _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b))
    }

    /// [`super::ceil`] on every lane: SSE4.1's rounding instruction when `SSE41` (IEEE
    /// ceil, the same bits for every input), else the same steps as the scalar version
    /// (`max`/`min` pick their second operand on NaN, as the scalar comparisons do).
    #[inline(always)]
    unsafe fn ceil<const SSE41: bool>(x: __m128) -> __m128 {
        if SSE41 {
            return ceil_sse41(x);
        }
        let whole = _mm_set1_ps(WHOLE_FROM);
        let inside = _mm_min_ps(_mm_max_ps(x, _mm_set1_ps(-WHOLE_FROM)), whole);
        let truncated = _mm_cvtepi32_ps(_mm_cvttps_epi32(inside));
        let up = _mm_add_ps(truncated, _mm_and_ps(_mm_cmplt_ps(truncated, inside), _mm_set1_ps(1.0)));
        let sign = _mm_set1_ps(-0.0);
        let up = _mm_or_ps(up, _mm_and_ps(x, sign));
        select(_mm_cmplt_ps(_mm_andnot_ps(sign, x), whole), up, x)
    }

    /// `_mm_ceil_ps`, inlined into callers compiled for SSE4.1 (not `inline(always)`, which
    /// `target_feature` forbids; it is one instruction, and is inlined).
    #[inline]
    #[target_feature(enable = "sse4.1")]
    unsafe fn ceil_sse41(x: __m128) -> __m128 {
        _mm_ceil_ps(x)
    }

    /// `mask ? a : b`, lane by lane, for integers.
    #[inline(always)]
    unsafe fn select_int(mask: __m128i, a: __m128i, b: __m128i) -> __m128i {
        _mm_or_si128(_mm_and_si128(mask, a), _mm_andnot_si128(mask, b))
    }

    /// `v` with its last lane replaced by `last`'s.
    #[inline(always)]
    unsafe fn with_last(v: __m128, last: __m128) -> __m128 {
        _mm_shuffle_ps::<{ lanes(0, 1, 0, 2) }>(v, _mm_shuffle_ps::<{ lanes(2, 2, 3, 3) }>(v, last))
    }

    /// The lanes as floats.
    #[inline(always)]
    unsafe fn floats(v: __m128) -> [f32; 4] {
        std::mem::transmute(v)
    }

    /// The setup's results, kept in registers until a span is known to be drawn. Lanes
    /// left, right edge of the top half, then of the bottom half.
    pub(super) struct Setup {
        start_x: __m128,
        dxdy: __m128,
        first_row: __m128i,
        /// Each half's rows, in both its lanes.
        rows: __m128i,
        /// The edges' dx, dy: bot, then maj.
        bot_maj: __m128,
        one_over_area: f32,
        top_y: f32,
    }

    /// `Coverage::columns` of a half's left and right edge, both in one vector: the same
    /// operations on each lane as `Walk::column` (`max`/`min` pick the bound on NaN, as
    /// the scalar `max`/`min` do).
    #[derive(Clone, Copy)]
    pub(super) struct EdgePair {
        start_x: __m128,
        dxdy: __m128,
    }

    impl EdgePair {
        #[inline(always)]
        pub(super) fn new(left: &Walk, right: &Walk) -> EdgePair {
            // SAFETY: SSE2 is part of x86_64.
            unsafe { EdgePair { start_x: _mm_setr_ps(left.start_x, right.start_x, 0.0, 0.0), dxdy: _mm_setr_ps(left.dxdy, right.dxdy, 0.0, 0.0) } }
        }

        #[inline(always)]
        pub(super) unsafe fn columns(&self, i: i32, clip: &RasterClip) -> (i32, i32) {
            let x = _mm_add_ps(self.start_x, _mm_mul_ps(_mm_set1_ps(i as f32), self.dxdy));
            let x = _mm_min_ps(_mm_max_ps(x, _mm_set1_ps(-2_147_483_648.0)), _mm_set1_ps(2_147_483_520.0));
            let column = _mm_cvttps_epi32(x);
            let (left, right) = (_mm_cvtsi128_si32(column), _mm_cvtsi128_si32(_mm_shuffle_epi32::<1>(column)));
            (left.max(clip.min_x), right.min(clip.max_x))
        }
    }

    impl Setup {
        /// # Safety
        /// Needs SSE2, and SSE4.1 when `SSE41`; y must lie inside `SIMD_SETUP_REACH` (a NaN
        /// only in the middle vertex).
        #[inline(always)]
        pub(super) unsafe fn new<const SSE41: bool>(p: &[&RasterPoint; 3]) -> Option<Setup> {
            // x and y of each vertex (adjacent: `RasterPoint` is `repr(C)`), twice.
            let load = |v: &RasterPoint| _mm_castpd_ps(_mm_load1_pd(&v.x as *const f32 as *const f64));
            let (v0, v1, v2) = (load(p[0]), load(p[1]), load(p[2]));
            let ends = _mm_movelh_ps(v1, v2);
            // The edges' dx and dy: the short edges from the top (bot) and middle (top)
            // vertex, the long one (maj) from the top. Lanes: bot, maj, top, top.
            let bot_maj = _mm_sub_ps(ends, v0);
            let top = _mm_sub_ps(v2, v1);
            let dx = _mm_shuffle_ps::<{ lanes(0, 2, 0, 0) }>(bot_maj, top);
            let dy = _mm_shuffle_ps::<{ lanes(1, 3, 1, 1) }>(bot_maj, top);
            // bot.dx * maj.dy, maj.dx * bot.dy; their difference is the area.
            let products = _mm_mul_ps(dx, _mm_shuffle_ps::<{ lanes(1, 0, 0, 0) }>(dy, dy));
            let area = _mm_sub_ss(_mm_shuffle_ps::<{ lanes(1, 1, 1, 1) }>(products, products), products);
            let one_over_area = _mm_cvtss_f32(_mm_div_ss(_mm_set_ss(1.0), area));
            if !one_over_area.is_finite() {
                return None;
            }
            // Edge::start for the three edges.
            let offset = _mm_set1_ps(PIXEL_OFFSET);
            let tops = _mm_sub_ps(_mm_shuffle_ps::<{ lanes(1, 1, 1, 1) }>(v0, v1), offset);
            let bottoms = _mm_sub_ps(_mm_shuffle_ps::<{ lanes(1, 3, 1, 1) }>(ends, v2), offset);
            let start_y = ceil::<SSE41>(tops);
            let rows = _mm_cvttps_epi32(ceil::<SSE41>(_mm_sub_ps(bottoms, start_y)));
            let dxdy = _mm_and_ps(_mm_div_ps(dx, dy), _mm_cmpneq_ps(dy, _mm_setzero_ps()));
            let top_x = _mm_add_ps(_mm_shuffle_ps::<{ lanes(0, 0, 0, 0) }>(v0, v1), offset);
            let start_x = _mm_add_ps(top_x, _mm_mul_ps(_mm_sub_ps(start_y, tops), dxdy));
            // The long edge advanced past the first half's rows, in the last lane: bot, maj,
            // top, maj advanced.
            let first_rows = _mm_cvtepi32_ps(rows);
            let first_rows = _mm_shuffle_ps::<{ lanes(0, 0, 0, 0) }>(first_rows, first_rows);
            let maj_dxdy = _mm_shuffle_ps::<{ lanes(1, 1, 1, 1) }>(dxdy, dxdy);
            let second_x = _mm_add_ps(_mm_shuffle_ps::<{ lanes(1, 1, 1, 1) }>(start_x, start_x), _mm_mul_ps(first_rows, maj_dxdy));
            let second_y = _mm_add_ps(_mm_shuffle_ps::<{ lanes(1, 1, 1, 1) }>(start_y, start_y), first_rows);
            let (walk_x, walk_y) = (with_last(start_x, second_x), with_last(start_y, second_y));
            let walk_dxdy = _mm_shuffle_ps::<{ lanes(0, 1, 2, 1) }>(dxdy, dxdy);
            // A negative area puts the long edge on the left.
            let long_left = _mm_cmplt_ps(_mm_set1_ps(one_over_area), _mm_setzero_ps());
            let halves = |v: __m128| select(long_left, _mm_shuffle_ps::<{ lanes(1, 0, 3, 2) }>(v, v), v);
            Some(Setup {
                start_x: halves(walk_x),
                dxdy: halves(walk_dxdy),
                first_row: _mm_cvttps_epi32(halves(walk_y)),
                // bot's rows, then top's.
                rows: _mm_shuffle_epi32::<{ lanes(0, 0, 2, 2) }>(rows),
                bot_maj,
                one_over_area,
                top_y: _mm_cvtss_f32(tops),
            })
        }

        /// `Coverage::any_span` for both halves at once, a row of each per step: the same
        /// rows (the clip's rows from each half's first row) and the same columns.
        #[inline(always)]
        pub(super) unsafe fn any_span(&self, clip: RasterClip) -> bool {
            // Every value here is far inside i32 (see `SIMD_SETUP_REACH`).
            let max = |a: __m128i, b: __m128i| select_int(_mm_cmpgt_epi32(a, b), a, b);
            let min = |a: __m128i, b: __m128i| select_int(_mm_cmplt_epi32(a, b), a, b);
            let first = _mm_shuffle_epi32::<{ lanes(0, 0, 2, 2) }>(self.first_row);
            let lo = max(_mm_set1_epi32(clip.min_y), first);
            let hi = min(_mm_set1_epi32(clip.max_y), _mm_add_epi32(first, self.rows));
            let mut row = _mm_sub_epi32(lo, first);
            let mut left = _mm_sub_epi32(hi, lo);
            let (min_x, max_x) = (_mm_set1_epi32(clip.min_x), _mm_set1_epi32(clip.max_x));
            let (low, high) = (_mm_set1_ps(-2_147_483_648.0), _mm_set1_ps(2_147_483_520.0));
            loop {
                let active = _mm_cmpgt_epi32(left, _mm_setzero_si128());
                if _mm_movemask_ps(_mm_castsi128_ps(active)) == 0 {
                    return false;
                }
                // Walk::column on every lane.
                let x = _mm_add_ps(self.start_x, _mm_mul_ps(_mm_cvtepi32_ps(row), self.dxdy));
                let column = _mm_cvttps_epi32(_mm_min_ps(_mm_max_ps(x, low), high));
                let x0 = _mm_shuffle_epi32::<{ lanes(0, 0, 2, 2) }>(column);
                let x1 = _mm_shuffle_epi32::<{ lanes(1, 1, 3, 3) }>(column);
                // max(x0, min_x) < min(x1, max_x), the clip not being empty.
                let inside = _mm_and_si128(_mm_cmplt_epi32(x0, x1), _mm_and_si128(_mm_cmplt_epi32(x0, max_x), _mm_cmplt_epi32(min_x, x1)));
                if _mm_movemask_ps(_mm_castsi128_ps(_mm_and_si128(inside, active))) != 0 {
                    return true;
                }
                let one = _mm_set1_epi32(1);
                (row, left) = (_mm_add_epi32(row, one), _mm_sub_epi32(left, one));
            }
        }

        /// The rows as [`ContiguousRows`] (see there).
        #[inline(always)]
        pub(super) unsafe fn contiguous_rows(&self, clip: &RasterClip) -> Option<ContiguousRows> {
            let first: [i32; 4] = std::mem::transmute(self.first_row);
            let rows: [i32; 4] = std::mem::transmute(self.rows);
            ContiguousRows::of([(first[0], rows[0]), (first[2], rows[2])], clip)
        }

        /// The edges as the AVX2 span walk takes them: each half's rows counted from its left
        /// edge's first row, as `finish`'s coverage counts them.
        #[cfg(target_arch = "x86_64")]
        #[inline(always)]
        pub(super) unsafe fn half_edges(&self) -> HalfEdges {
            HalfEdges { start_x: self.start_x, dxdy: self.dxdy, first_row: _mm_shuffle_epi32::<{ lanes(0, 0, 2, 2) }>(self.first_row) }
        }

        /// The planes' geometry and the coverage.
        #[inline(always)]
        pub(super) unsafe fn finish(&self, p: &[&RasterPoint; 3]) -> (PlaneGeometry, Coverage) {
            let (x, d) = (floats(self.start_x), floats(self.dxdy));
            let first: [i32; 4] = std::mem::transmute(self.first_row);
            let rows: [i32; 4] = std::mem::transmute(self.rows);
            let walk = |k: usize| Walk { start_x: x[k], dxdy: d[k], first_row: first[k] };
            let coverage = Coverage { halves: [(walk(0), walk(1), rows[0]), (walk(2), walk(3), rows[2])] };
            let [bot_dx, bot_dy, maj_dx, maj_dy] = floats(self.bot_maj);
            let geometry = PlaneGeometry { bot_dx, bot_dy, maj_dx, maj_dy, one_over_area: self.one_over_area, x0: p[0].x - PIXEL_OFFSET, y0: self.top_y };
            (geometry, coverage)
        }
    }
}

/// Sets `interp` to the planes of everything the triangle interpolates (the edges' `dx`/`dy`
/// and the area are those of the sorted vertices `p`): the first `count` varyings of a flat
/// triangle; of a smooth triangle's only those from the first to the last in the set `read`
/// (per-pixel lighting of the normal alone: 3 of 10, in one SIMD call rather than 3). The
/// others keep what an earlier triangle left, which the span loops do not read.
#[inline(always)]
fn set_interpolants(interp: &mut Interpolants, p: &[&RasterPoint; 3], g: &PlaneGeometry, v: &[RasterPoint; 3], shading: Shading, count: usize, read: u64) {
    let [z, w] = simd::two_planes_through(g, [[p[0].z, p[0].w], [p[1].z, p[1].w], [p[2].z, p[2].w]]);
    match shading {
        // The GL layer puts the provoking vertex's values in vertex 0.
        Shading::Flat => interp.set_flat(z, w, v[0].varyings, count),
        Shading::Smooth => {
            let count = count.min(MAX_VARYINGS);
            (interp.z, interp.w, interp.count, interp.perspective) = (z, w, count, true);
            let varyings = &mut interp.varyings;
            // Not `[0, 1, 2].map(..)`, which is a call.
            let (a, b, c) = (&p[0].varyings[..count], &p[1].varyings[..count], &p[2].varyings[..count]);
            let weights = [p[0].w, p[1].w, p[2].w];
            let std::ops::Range { start: mut i, end } = read_range(read, count);
            // Four at a time where there is a SIMD version (colours are four varyings), past
            // `end` where the varyings are there.
            while i < end && i + 4 <= count {
                let values = [&a[i..i + 4], &b[i..i + 4], &c[i..i + 4]];
                let Some(planes) = simd::planes_through(g, values, weights) else { break };
                varyings[i..i + 4].copy_from_slice(&planes);
                i += 4;
            }
            for i in i..end {
                varyings[i] = g.plane_through([a[i] * weights[0], b[i] * weights[1], c[i] * weights[2]]);
            }
        }
    }
}

impl Coverage {
    /// The rows `begin..end` of a half (counted from its first row) that lie inside `clip`,
    /// and that first row. In i64 so that absurd (unclipped) coordinates cannot overflow.
    #[inline(always)]
    fn rows_in(left: &Walk, rows: i32, clip: &RasterClip) -> (i64, i64, i64) {
        let first_row = left.first_row as i64;
        let begin = (clip.min_y as i64).max(first_row) - first_row;
        let end = (clip.max_y as i64).min(first_row + rows as i64) - first_row;
        (first_row, begin, end)
    }

    /// The columns `x0..x1` of row `i` of a half, clipped; `i` lies inside the clip rectangle,
    /// so it fits in i32.
    #[inline(always)]
    fn columns(left: &Walk, right: &Walk, i: i64, clip: &RasterClip) -> (i32, i32) {
        (left.column(i as i32).max(clip.min_x), right.column(i as i32).min(clip.max_x))
    }

    /// Whether any span lies inside `clip`.
    #[inline(always)]
    fn any_span(&self, clip: RasterClip) -> bool {
        self.halves.iter().any(|(left, right, rows)| {
            let (_, begin, end) = Self::rows_in(left, *rows, &clip);
            (begin..end).any(|i| {
                let (x0, x1) = Self::columns(left, right, i, &clip);
                x0 < x1
            })
        })
    }
}

impl Spans for Coverage {
    #[inline(always)]
    fn is_tall(&self) -> bool {
        self.halves[0].2.saturating_add(self.halves[1].2) >= TALL_ROWS
    }

    #[inline(always)]
    fn each_span(&self, clip: RasterClip, visitor: &mut impl SpanVisitor) {
        for (left, right, rows) in &self.halves {
            let (first_row, begin, end) = Self::rows_in(left, *rows, &clip);
            #[cfg(target_arch = "x86_64")]
            let edges = sse2::EdgePair::new(left, right);
            for i in begin..end {
                #[cfg(target_arch = "x86_64")]
                // SAFETY: SSE2 is part of x86_64.
                let (x0, x1) = unsafe { edges.columns(i as i32, &clip) };
                #[cfg(not(target_arch = "x86_64"))]
                let (x0, x1) = Self::columns(left, right, i, &clip);
                if x0 < x1 {
                    visitor.span((first_row + i) as i32, x0, x1);
                }
            }
        }
    }

    #[inline(always)]
    unsafe fn each_quad_row(&self, clip: RasterClip, visitor: &mut impl QuadRowVisitor) -> bool {
        #[cfg(target_arch = "x86_64")]
        {
            let Some(rows) = self.contiguous_rows(&clip) else { return false };
            let edges = avx2::HalfEdges::of(self);
            avx2::each_quad_row_from(&edges, rows.begin & !1, rows, clip, visitor);
            true
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let _ = (clip, visitor);
            false
        }
    }
}

/// The rows of a [`Coverage`] whose halves follow each other (the second starting where the
/// first ends, as they always do inside `SIMD_SETUP_REACH` but for rare rounding), clipped:
/// `begin..end`, and the second half's first row, kept inside those.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ContiguousRows {
    begin: i32,
    end: i32,
    /// The rows from here on are the second half's (the first half's lie before it).
    split: i32,
}

impl Coverage {
    /// The coverage's rows as [`ContiguousRows`], or `None` where the halves do not follow
    /// each other.
    #[inline(always)]
    fn contiguous_rows(&self, clip: &RasterClip) -> Option<ContiguousRows> {
        let [(first, _, first_rows), (second, _, second_rows)] = &self.halves;
        ContiguousRows::of([(first.first_row, *first_rows), (second.first_row, *second_rows)], clip)
    }
}

impl ContiguousRows {
    /// From each half's first row and row count.
    #[inline(always)]
    fn of(halves: [(i32, i32); 2], clip: &RasterClip) -> Option<ContiguousRows> {
        let [(first_row, first_rows), (split, second_rows)] = halves;
        let (first_row, split) = (first_row as i64, split as i64);
        if first_rows < 0 || second_rows < 0 || split != first_row + first_rows as i64 {
            return None;
        }
        let begin = (clip.min_y as i64).max(first_row);
        let end = (clip.max_y as i64).min(split + second_rows as i64).max(begin);
        // begin..end lies inside the clip's rows; the split is kept in them too.
        let split = split.clamp(begin, end);
        Some(ContiguousRows { begin: begin as i32, end: end as i32, split: split as i32 })
    }
}

/// The spans of the 8 rows from the even row `top` (clipped; [`RowSpan::EMPTY`] in a row
/// without one), and a bit for each quad row of them where either row has a span.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RowBlock {
    x0: [i32; 8],
    x1: [i32; 8],
    top: i32,
    /// Bit `2k`: rows `top + 2k` or `top + 2k + 1` have a span.
    quads: u32,
}

/// A triangle's coverage as the set-up leaves it for the span walk: with its first rows' spans
/// already worked out, where its halves follow each other (see [`ContiguousRows`]).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct SetUpCoverage {
    coverage: Coverage,
    first: Option<(ContiguousRows, RowBlock)>,
}

impl Spans for SetUpCoverage {
    #[inline(always)]
    fn is_tall(&self) -> bool {
        self.coverage.is_tall()
    }

    #[inline(always)]
    fn each_span(&self, clip: RasterClip, visitor: &mut impl SpanVisitor) {
        self.coverage.each_span(clip, visitor)
    }

    /// From the block the set-up worked out, which was for the same clip rectangle (the
    /// sink's); the rows after it as [`Coverage`] walks them.
    #[inline(always)]
    unsafe fn each_quad_row(&self, clip: RasterClip, visitor: &mut impl QuadRowVisitor) -> bool {
        #[cfg(target_arch = "x86_64")]
        {
            // Without the set-up's block (rare), the spans are walked row by row: a copy of the
            // visitor inlined here for them would lengthen the build for nothing.
            let Some((rows, block)) = &self.first else { return false };
            avx2::visit(block, visitor);
            let next = block.top + 8;
            if next < rows.end {
                avx2::each_quad_row_from(&avx2::HalfEdges::of(&self.coverage), next, *rows, clip, visitor);
            }
            true
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let _ = (clip, visitor);
            false
        }
    }
}

/// [`Spans::each_quad_row`] for a [`Coverage`]: the columns of 8 rows at a time, each lane
/// doing exactly what [`sse2::EdgePair::columns`] does for its row (the same operations, so
/// the same bits), without a branch per row.
#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::{ContiguousRows, Coverage, QuadRowVisitor, RasterClip, RowBlock, RowSpan};
    use std::arch::x86_64::*;

    /// Both halves' edges in the lanes of SSE vectors: the left and right edge of the first
    /// half, then of the second (the set-up's layout). Each half's rows count from its left
    /// edge's first row, for both its edges.
    pub(super) struct HalfEdges {
        pub(super) start_x: __m128,
        pub(super) dxdy: __m128,
        pub(super) first_row: __m128i,
    }

    impl HalfEdges {
        #[inline(always)]
        pub(super) fn of(coverage: &Coverage) -> HalfEdges {
            let [(l0, r0, _), (l1, r1, _)] = &coverage.halves;
            // SAFETY: SSE2 is part of x86_64.
            unsafe {
                HalfEdges {
                    start_x: _mm_setr_ps(l0.start_x, r0.start_x, l1.start_x, r1.start_x),
                    dxdy: _mm_setr_ps(l0.dxdy, r0.dxdy, l1.dxdy, r1.dxdy),
                    first_row: _mm_setr_epi32(l0.first_row, l0.first_row, l1.first_row, l1.first_row),
                }
            }
        }
    }

    /// The [`RowBlock`] from the even row `top`.
    ///
    /// # Safety
    /// The CPU has AVX2.
    #[inline(always)]
    pub(super) unsafe fn row_block(edges: &HalfEdges, top: i32, rows: ContiguousRows, clip: RasterClip) -> RowBlock {
        let row = _mm256_add_epi32(_mm256_set1_epi32(top), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
        // Each lane's half picks its edges' lanes: 0 and 1, or 2 and 3.
        let second = _mm256_cmpgt_epi32(_mm256_add_epi32(row, _mm256_set1_epi32(1)), _mm256_set1_epi32(rows.split));
        let left_lane = _mm256_and_si256(second, _mm256_set1_epi32(2));
        let right_lane = _mm256_add_epi32(left_lane, _mm256_set1_epi32(1));
        let lanes = |v: __m128, at: __m256i| _mm256_permutevar8x32_ps(_mm256_castps128_ps256(v), at);
        let first_row = _mm256_permutevar8x32_epi32(_mm256_castsi128_si256(edges.first_row), left_lane);
        let i = _mm256_cvtepi32_ps(_mm256_sub_epi32(row, first_row));
        let (low, high) = (_mm256_set1_ps(-2_147_483_648.0), _mm256_set1_ps(2_147_483_520.0));
        let column = |at: __m256i| {
            let x = _mm256_add_ps(lanes(edges.start_x, at), _mm256_mul_ps(i, lanes(edges.dxdy, at)));
            _mm256_cvttps_epi32(_mm256_min_ps(_mm256_max_ps(x, low), high))
        };
        let x0 = _mm256_max_epi32(column(left_lane), _mm256_set1_epi32(clip.min_x));
        let x1 = _mm256_min_epi32(column(right_lane), _mm256_set1_epi32(clip.max_x));
        let in_rows = _mm256_andnot_si256(_mm256_cmpgt_epi32(_mm256_set1_epi32(rows.begin), row), _mm256_cmpgt_epi32(_mm256_set1_epi32(rows.end), row));
        let live = _mm256_and_si256(in_rows, _mm256_cmpgt_epi32(x1, x0));
        let mut block = RowBlock { x0: [0; 8], x1: [0; 8], top, quads: 0 };
        let empty = |x: i32| _mm256_set1_epi32(x);
        _mm256_storeu_si256(block.x0.as_mut_ptr() as *mut __m256i, _mm256_blendv_epi8(empty(RowSpan::EMPTY.x0), x0, live));
        _mm256_storeu_si256(block.x1.as_mut_ptr() as *mut __m256i, _mm256_blendv_epi8(empty(RowSpan::EMPTY.x1), x1, live));
        let rows_live = _mm256_movemask_ps(_mm256_castsi256_ps(live)) as u32;
        block.quads = (rows_live | rows_live >> 1) & 0x55;
        block
    }

    /// Hands the block's quad rows with a span to `visitor`, top to bottom.
    #[inline(always)]
    pub(super) fn visit(block: &RowBlock, visitor: &mut impl QuadRowVisitor) {
        let mut quads = block.quads;
        while quads != 0 {
            let k = quads.trailing_zeros() as usize;
            visitor.quad_row(block.top + k as i32, RowSpan { x0: block.x0[k], x1: block.x1[k] }, RowSpan { x0: block.x0[k + 1], x1: block.x1[k + 1] });
            quads &= quads - 1;
        }
    }

    /// The quad rows from the even row `top` to the end of `rows`.
    ///
    /// # Safety
    /// The CPU has AVX2.
    #[inline(always)]
    pub(super) unsafe fn each_quad_row_from(edges: &HalfEdges, mut top: i32, rows: ContiguousRows, clip: RasterClip, visitor: &mut impl QuadRowVisitor) {
        while top < rows.end {
            visit(&row_block(edges, top, rows, clip), visitor);
            top += 8;
        }
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// A coordinate near `centre`: `reach` away at most, often just off a pixel centre or a
    /// pixel boundary (a few ulps either side), where a wrong rejection would show.
    pub(in crate::raster) fn coordinate(rnd: &mut impl FnMut() -> f32, centre: f32, reach: f32) -> f32 {
        let x = centre + (rnd() - 0.5) * reach;
        let ulps = (rnd() * 4.0) as u32;
        let up = rnd() < 0.5;
        let nudge = |x: f32| f32::from_bits(if up { x.to_bits() + ulps } else { x.to_bits().saturating_sub(ulps) });
        match (rnd() * 4.0) as u32 {
            0 => nudge(x.floor() + 0.5),
            1 => nudge(x.round()),
            _ => x,
        }
    }

    fn assert_ceil_matches(x: f32) {
        assert_eq!(ceil(x).to_bits(), x.ceil().to_bits(), "ceil({x:e}), bits {:#010x}", x.to_bits());
    }

    /// The branchless ceil against the library's on a dense sample of all f32 (every 331st
    /// bit pattern: both signs, every exponent, NaNs and infinities) and on every f32 within
    /// 5,000 ulps of the values where its steps change: zero, halves and whole numbers up to
    /// 64, 2^22, 2^23, 2^24 and 2^31.
    #[test]
    fn branchless_ceil_matches_the_library_bit_for_bit() {
        for bits in (0..=u32::MAX).step_by(331) {
            assert_ceil_matches(f32::from_bits(bits));
        }
        let mut boundaries: Vec<f32> = (0..=128).map(|k| k as f32 * 0.5).collect();
        boundaries.extend([4_194_304.0, WHOLE_FROM, 16_777_216.0, 2_147_483_648.0, f32::MAX, f32::INFINITY]);
        for b in boundaries {
            for sign in [1.0f32, -1.0] {
                let centre = (b * sign).to_bits() as i64;
                for bits in (centre - 5_000).max(0)..=(centre + 5_000).min(u32::MAX as i64) {
                    assert_ceil_matches(f32::from_bits(bits as u32));
                }
            }
        }
    }

    /// Every f32 (22 s in release): `cargo test --release --lib ceil -- --ignored`.
    #[test]
    #[ignore]
    fn branchless_ceil_matches_the_library_for_every_f32() {
        for bits in 0..=u32::MAX {
            let x = f32::from_bits(bits);
            if ceil(x).to_bits() != x.ceil().to_bits() {
                assert_ceil_matches(x);
            }
        }
    }

    /// The bits of everything a setup gives.
    fn setup_bits(s: Option<(PlaneGeometry, Coverage)>) -> Option<Vec<u32>> {
        let (g, c) = s?;
        let mut bits = vec![g.bot_dx, g.bot_dy, g.maj_dx, g.maj_dy, g.one_over_area, g.x0, g.y0].iter().map(|f| f.to_bits()).collect::<Vec<_>>();
        for (left, right, rows) in c.halves {
            for w in [left, right] {
                bits.extend([w.start_x.to_bits(), w.dxdy.to_bits(), w.first_row as u32]);
            }
            bits.push(rows as u32);
        }
        Some(bits)
    }

    /// A coordinate that is often an edge case: zeros of either sign, whole and half numbers,
    /// a few ulps off them, tiny and subnormal, huge (up to and past the SIMD setup's reach),
    /// infinite or NaN; else anywhere in a small window.
    fn edge_case_coordinate(rnd: &mut impl FnMut() -> f32, centre: f32) -> f32 {
        let ulps = |x: f32, n: u32| f32::from_bits(x.to_bits().wrapping_add(n));
        let pick = (rnd() * 16.0) as u32;
        let sign = if rnd() < 0.5 { -1.0 } else { 1.0 };
        match pick {
            0 => 0.0 * sign,
            1 => sign * f32::INFINITY,
            2 => f32::NAN,
            3 => sign * 1e-42 * rnd(),
            4 => sign * rnd() * 1e-6,
            5 => sign * SIMD_SETUP_REACH * (0.999 + rnd() * 0.002),
            6 => sign * f32::MAX * rnd(),
            7 => sign * (rnd() * 4e9),
            8 => ulps(SIMD_SETUP_REACH * sign, (rnd() * 5.0) as u32) ,
            9 | 10 => ulps((centre + (rnd() - 0.5) * 8.0).round() * 0.5, (rnd() * 3.0) as u32),
            _ => coordinate(rnd, centre, 6.0),
        }
    }

    /// The SSE2 setup against the scalar one, bit for bit, on triangles that are mostly edge
    /// cases (zero areas from repeated or collinear vertices, infinities, NaN, huge and tiny
    /// coordinates) and on ordinary small ones, with SSE2's rounding and SSE4.1's; and `setup`
    /// (which picks one) likewise.
    #[test]
    fn simd_setup_matches_the_scalar_one_bit_for_bit() {
        let mut seed = 11u32;
        let mut rnd = move || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 8) as f32 / (1u32 << 24) as f32
        };
        let (mut compared, mut some) = (0, 0);
        for i in 0..400_000 {
            let centre = 20.0 + rnd() * 100.0;
            let mut xy = [0.0f32; 6];
            for c in &mut xy {
                *c = if i % 3 == 0 { coordinate(&mut rnd, centre, 3.0) } else { edge_case_coordinate(&mut rnd, centre) };
            }
            // Zero areas: a repeated vertex, or a collinear one.
            match i % 11 {
                0 => (xy[4], xy[5]) = (xy[0], xy[1]),
                1 => (xy[4], xy[5]) = (xy[0] + (xy[2] - xy[0]) * 2.0, xy[1] + (xy[3] - xy[1]) * 2.0),
                2 => xy[3] = xy[1],
                _ => {}
            }
            let varyings = [0.0; 4];
            let v: [RasterPoint; 3] = std::array::from_fn(|k| RasterPoint { x: xy[2 * k], y: xy[2 * k + 1], z: 0.0, w: 1.0, varyings: &varyings });
            let p = sort_by_y(&v);
            let scalar = setup_bits(scalar_setup(&p));
            assert_eq!(setup_bits(setup(&p)), scalar, "setup of {xy:?}");
            if p[0].y > -SIMD_SETUP_REACH && p[2].y < SIMD_SETUP_REACH {
                // SAFETY: SSE2 is part of x86_64; y is inside the reach.
                #[cfg(target_arch = "x86_64")]
                assert_eq!(setup_bits(unsafe { sse2::Setup::new::<false>(&p).map(|s| s.finish(&p)) }), scalar, "SSE2 setup of {xy:?}");
                // SAFETY: only where the CPU has SSE4.1.
                #[cfg(target_arch = "x86_64")]
                if std::arch::is_x86_feature_detected!("sse4.1") {
                    assert_eq!(setup_bits(unsafe { sse2::Setup::new::<true>(&p).map(|s| s.finish(&p)) }), scalar, "SSE4.1 setup of {xy:?}");
                }
                compared += 1;
                some += scalar.is_some() as u32;
            }
        }
        assert!(compared > 100_000 && some > 50_000, "{compared} compared, {some} with an area");
    }

    /// The spans `each_span` visits (the edges walked two at a time in SSE2 lanes).
    fn spans_of(coverage: &Coverage, clip: RasterClip) -> Vec<(i32, i32, i32)> {
        let mut spans = Vec::new();
        coverage.each_span(clip, &mut |row, x0, x1| spans.push((row, x0, x1)));
        spans
    }

    /// The spans `each_quad_row` hands over, in the order given (`None` where it declines, or
    /// without AVX2), checking that each call is one quad row below the last with a span in it.
    fn quad_row_spans_of(coverage: &impl Spans, clip: RasterClip) -> Option<Vec<(i32, i32, i32)>> {
        struct Collect(Vec<(i32, i32, i32)>, Option<i32>);
        impl QuadRowVisitor for Collect {
            fn quad_row(&mut self, top_row: i32, top: RowSpan, bottom: RowSpan) {
                assert_eq!(top_row & 1, 0, "{top_row} is a quad row's top");
                assert!(self.1.is_none_or(|last| top_row > last), "quad rows in order");
                assert!(top.x0 < top.x1 || bottom.x0 < bottom.x1, "a quad row with a span");
                self.1 = Some(top_row);
                for (row, span) in [(top_row, top), (top_row + 1, bottom)] {
                    if span.x0 < span.x1 {
                        self.0.push((row, span.x0, span.x1));
                    } else {
                        assert_eq!((span.x0, span.x1), (RowSpan::EMPTY.x0, RowSpan::EMPTY.x1));
                    }
                }
            }
        }
        if !crate::raster::has_avx2() {
            return None;
        }
        let mut collect = Collect(Vec::new(), None);
        // SAFETY: the CPU has AVX2.
        unsafe { coverage.each_quad_row(clip, &mut collect) }.then_some(collect.0)
    }

    /// The spans walked one edge at a time with `Walk::column`.
    fn scalar_spans_of(coverage: &Coverage, clip: RasterClip) -> Vec<(i32, i32, i32)> {
        let mut spans = Vec::new();
        for (left, right, rows) in &coverage.halves {
            let (first_row, begin, end) = Coverage::rows_in(left, *rows, &clip);
            for i in begin..end {
                let (x0, x1) = Coverage::columns(left, right, i, &clip);
                if x0 < x1 {
                    spans.push(((first_row + i) as i32, x0, x1));
                }
            }
        }
        spans
    }

    /// The SSE2 setup's `any_span` against the coverage's, and the spans `each_span` visits
    /// against those walked one edge at a time, on small triangles (many of them covering no
    /// pixel centre), slivers, larger ones and edge cases, each in random clip rectangles
    /// (some a single row or column, some missing the triangle).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn simd_any_span_matches_the_coverage_s() {
        let mut seed = 5u32;
        let mut rnd = move || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 8) as f32 / (1u32 << 24) as f32
        };
        let (mut compared, mut spans, mut by_quad_row) = (0, 0, 0);
        for i in 0..300_000 {
            let centre = 4.0 + rnd() * 40.0;
            let reach = [0.5, 1.0, 2.0, 8.0, 40.0][i % 5];
            let mut xy = [0.0f32; 6];
            for c in &mut xy {
                *c = if i % 7 == 0 { edge_case_coordinate(&mut rnd, centre) } else { coordinate(&mut rnd, centre, reach) };
            }
            if i % 3 == 0 {
                // A sliver: the third vertex close to the line through the other two.
                let t = rnd() * 2.0 - 0.5;
                xy[4] = xy[0] + (xy[2] - xy[0]) * t + (rnd() - 0.5) * 0.01;
                xy[5] = xy[1] + (xy[3] - xy[1]) * t;
            }
            let varyings = [0.0; 4];
            let v: [RasterPoint; 3] = std::array::from_fn(|k| RasterPoint { x: xy[2 * k], y: xy[2 * k + 1], z: 0.0, w: 1.0, varyings: &varyings });
            let p = sort_by_y(&v);
            if !(p[0].y > -SIMD_SETUP_REACH && p[2].y < SIMD_SETUP_REACH) {
                continue;
            }
            // SAFETY: SSE2 is part of x86_64; y is inside the reach.
            let Some(packed) = (unsafe { sse2::Setup::new::<false>(&p) }) else { continue };
            let (_, coverage) = scalar_setup(&p).expect("the same area");
            for _ in 0..4 {
                // Near the centre, in the framebuffer (coordinates from 0).
                let near = |rnd: &mut dyn FnMut() -> f32| (centre - 1.0 - reach * 0.5 + rnd() * (reach + 1.0)).max(0.0) as i32;
                let (x0, y0) = (near(&mut rnd), near(&mut rnd));
                let (w, h) = (1 + (rnd() * rnd() * 2.0 * reach) as i32, 1 + (rnd() * rnd() * 2.0 * reach) as i32);
                let clip = RasterClip { min_x: x0, max_x: x0 + w, min_y: y0, max_y: y0 + h };
                let expected = coverage.any_span(clip);
                // SAFETY: as above.
                assert_eq!(unsafe { packed.any_span(clip) }, expected, "{xy:?} in {clip:?}");
                let each = spans_of(&coverage, clip);
                assert_eq!(each, scalar_spans_of(&coverage, clip), "spans of {xy:?} in {clip:?}");
                if crate::raster::has_avx2() {
                    // The first rows worked out by the set-up, the rest by the walk.
                    // SAFETY: the CPU has AVX2.
                    let set_up = unsafe { finish_with_a_span::<true>(&packed, &p, clip) };
                    assert_eq!(set_up.is_some(), expected, "a span of {xy:?} in {clip:?}");
                    if let Some((_, set_up)) = set_up {
                        match quad_row_spans_of(&set_up, clip) {
                            Some(walked) => assert_eq!(walked, each, "the set-up's quad rows of {xy:?} in {clip:?}"),
                            // Walked a span at a time.
                            None => assert!(set_up.first.is_none() && coverage.contiguous_rows(&clip).is_none(), "declined {xy:?}"),
                        }
                    }
                }
                let [(first, _, first_rows), (second, _, _)] = coverage.halves;
                let halves_follow = second.first_row == first.first_row + first_rows;
                match quad_row_spans_of(&coverage, clip) {
                    Some(by_quad_rows) => {
                        assert_eq!(by_quad_rows, each, "quad rows of {xy:?} in {clip:?}");
                        by_quad_row += 1;
                    }
                    None => assert!(!halves_follow || !crate::raster::has_avx2(), "declined {xy:?}"),
                }
                compared += 1;
                spans += expected as u32;
            }
        }
        assert!(spans > 20_000 && compared - spans > 20_000, "{spans} of {compared} with a span");
        // The halves fail to follow each other only where a row count rounds (edge cases).
        assert!(by_quad_row * 1000 > compared * 999 || !crate::raster::has_avx2(), "{by_quad_row} of {compared} by quad rows");
    }
}
