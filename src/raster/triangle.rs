//! Triangle setup and scan conversion, in raster space (see `plane.rs`), following softpipe's
//! arithmetic step by step so that coverage and interpolated values agree to the bit.
//!
//! The triangle is split at its middle vertex (in y) into two halves. Each covered raster row
//! is the run of pixel centres between the left and the right edge: a row is covered when
//! `y_top <= centre < y_bottom`, a pixel when `x_left < centre <= x_right` (so in GL's
//! upward window coordinates the top and right edges are in, the bottom and left edges out).
//! Both tests are done the way softpipe does them in f32, which makes shared edges watertight:
//! the two triangles on either side of an edge compute the same edge crossing for each row.

use super::plane::{FragmentSink, Interpolants, Plane, RasterClip, SpanVisitor, Spans};
use super::simd;
use super::{FragmentShader, Shading, MAX_VARYINGS};

/// A vertex in raster space.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RasterPoint<'a> {
    pub x: f32,
    pub y: f32,
    pub z: f32,
    /// 1 / clip w.
    pub w: f32,
    /// At least the primitive's varying count.
    pub varyings: &'a [f32],
}

/// `f32::ceil` without its libm call (x86_64's baseline has no rounding instruction): the same
/// result for every input, the sign of zero included.
#[inline(always)]
pub(crate) fn ceil(x: f32) -> f32 {
    // From 2^23 up every f32 is a whole number; NaN and the infinities stay as they are.
    if !(x.abs() < 8_388_608.0) {
        return x;
    }
    // SAFETY: |x| < 2^23, which an i32 holds (so no saturation is needed).
    let truncated = unsafe { x.to_int_unchecked::<i32>() } as f32;
    let up = if truncated < x { truncated + 1.0 } else { truncated };
    // Values in (-1, 0] round up to -0 when negative.
    if up == 0.0 { 0.0f32.copysign(x) } else { up }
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

    /// Positions the edge at the first row centre at or below `top_y`, spanning the rows whose
    /// centres lie above `bottom_y` (both already shifted by the pixel offset).
    fn start(&mut self, top_x: f32, top_y: f32, bottom_y: f32) {
        self.start_y = ceil(top_y);
        self.rows = ceil(bottom_y - self.start_y) as i32;
        self.dxdy = if self.dy != 0.0 { self.dx / self.dy } else { 0.0 };
        self.start_x = top_x + (self.start_y - top_y) * self.dxdy;
    }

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

    /// Moves the start past `rows` rows, for the long edge when the second half begins.
    fn advance(&mut self, rows: i32) {
        self.start_x += rows as f32 * self.dxdy;
        self.start_y += rows as f32;
    }
}

/// Which pixels a triangle covers: its two halves (top, then bottom), each a left and a right
/// edge and a number of rows.
struct Coverage {
    halves: [(Edge, Edge, i32); 2],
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
    fn new(p: &[&RasterPoint; 3], e: &SortedEdges) -> PlaneGeometry {
        PlaneGeometry {
            bot_dx: e.bot.dx,
            bot_dy: e.bot.dy,
            maj_dx: e.maj.dx,
            maj_dy: e.maj.dy,
            one_over_area: e.one_over_area,
            x0: p[0].x - PIXEL_OFFSET,
            y0: p[0].y - PIXEL_OFFSET,
        }
    }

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
/// pixels as drawing once. Nothing is drawn for a zero or non-finite area.
#[inline(always)]
pub(crate) fn draw_triangle<S: FragmentShader>(v: &[RasterPoint; 3], shading: Shading, varying_count: usize, sink: &mut FragmentSink<S>) {
    let clip = sink.clip;
    if clip.is_empty() {
        return;
    }
    let p = sort_by_y(v);
    let Some((edges, coverage)) = edges_of(&p) else { return };
    // Tiny triangles often cover no pixel centre, and a triangle binned into two bands often
    // has no row in the other: neither needs its planes.
    if coverage.any_span(clip) {
        // Built here and only borrowed after, never moved (it is a few hundred bytes).
        let interp = interpolants(&p, &edges, v, shading, varying_count);
        sink.spans(&interp, &coverage);
    }
}

/// The edges of the triangle with sorted vertices `p`, walked from their upper ends, and the
/// rows they bound; `None` for a zero or non-finite area.
#[inline(always)]
fn edges_of(p: &[&RasterPoint; 3]) -> Option<(SortedEdges, Coverage)> {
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
    e.maj.start(top_x, top_y, bottom_y);
    e.top.start(mid_x, mid_y, bottom_y);
    e.bot.start(top_x, top_y, mid_y);

    let first_rows = e.bot.rows;
    let mut maj_second = e.maj;
    maj_second.advance(first_rows);
    // A negative area puts the long edge on the left.
    let halves = if e.one_over_area < 0.0 {
        [(e.maj, e.bot, first_rows), (maj_second, e.top, e.top.rows)]
    } else {
        [(e.bot, e.maj, first_rows), (e.top, maj_second, e.top.rows)]
    };
    Some((e, Coverage { halves }))
}

/// The planes of everything the triangle interpolates (the edges' `dx`/`dy` and the area are
/// those of the sorted vertices `p`).
#[inline(always)]
fn interpolants(p: &[&RasterPoint; 3], e: &SortedEdges, v: &[RasterPoint; 3], shading: Shading, count: usize) -> Interpolants {
    let g = PlaneGeometry::new(p, e);
    let z = g.plane_through([p[0].z, p[1].z, p[2].z]);
    let w = g.plane_through([p[0].w, p[1].w, p[2].w]);
    match shading {
        // The GL layer puts the provoking vertex's values in vertex 0.
        Shading::Flat => Interpolants::flat(z, w, v[0].varyings, count),
        Shading::Smooth => {
            let mut varyings = [Plane::default(); MAX_VARYINGS];
            let count = count.min(MAX_VARYINGS);
            let [a, b, c] = [0, 1, 2].map(|k| &p[k].varyings[..count]);
            let weights = [p[0].w, p[1].w, p[2].w];
            let mut i = 0;
            // Four at a time where there is a SIMD version (colours are four varyings).
            while i + 4 <= count {
                let values = [&a[i..i + 4], &b[i..i + 4], &c[i..i + 4]];
                let Some(planes) = simd::planes_through(&g, values, weights) else { break };
                varyings[i..i + 4].copy_from_slice(&planes);
                i += 4;
            }
            for i in i..count {
                varyings[i] = g.plane_through([a[i] * weights[0], b[i] * weights[1], c[i] * weights[2]]);
            }
            Interpolants { z, w, varyings, count, perspective: true }
        }
    }
}

impl Coverage {
    /// The rows `begin..end` of a half (counted from its first row) that lie inside `clip`,
    /// and that first row. In i64 so that absurd (unclipped) coordinates cannot overflow.
    #[inline(always)]
    fn rows_in(left: &Edge, rows: i32, clip: &RasterClip) -> (i64, i64, i64) {
        let first_row = left.start_y as i32 as i64;
        let begin = (clip.min_y as i64).max(first_row) - first_row;
        let end = (clip.max_y as i64).min(first_row + rows as i64) - first_row;
        (first_row, begin, end)
    }

    /// The columns `x0..x1` of row `i` of a half, clipped; `i` lies inside the clip rectangle,
    /// so it fits in i32.
    #[inline(always)]
    fn columns(left: &Edge, right: &Edge, i: i64, clip: &RasterClip) -> (i32, i32) {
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
    fn each_span(&self, clip: RasterClip, visitor: &mut impl SpanVisitor) {
        for (left, right, rows) in &self.halves {
            let (first_row, begin, end) = Self::rows_in(left, *rows, &clip);
            for i in begin..end {
                let (x0, x1) = Self::columns(left, right, i, &clip);
                if x0 < x1 {
                    visitor.span((first_row + i) as i32, x0, x1);
                }
            }
        }
    }
}
