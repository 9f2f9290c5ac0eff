//! Dropping triangles that certainly draw nothing before they are queued.
//!
//! In a finely tessellated scene most triangles are smaller than a pixel, and many of them
//! cover no pixel centre. Each one queued costs a queue entry and a band job's set-up before
//! the set-up finds no span. [`certainly_draws_nothing`] finds most of them on the context's
//! thread, cheaply: by their box alone when it holds no row or no column centre, else by
//! testing the few pixel centres near the box against the edges, with margins that cover how
//! far the rasterizer's f32 edge walk may stray. It drops only triangles that draw nothing.

/// A vertex's position in GL window coordinates (x, y up): all these tests read.
pub(crate) type WindowXY = [f32; 2];

/// The bounding box of a triangle in GL window coordinates (y up).
#[derive(Clone, Copy, Debug)]
pub(crate) struct WindowBounds {
    pub x_lo: f32,
    pub x_hi: f32,
    pub y_lo: f32,
    pub y_hi: f32,
}

impl WindowBounds {
    /// The box of three vertices by plain comparisons (a NaN is skipped unless it comes first).
    #[inline(always)]
    pub(crate) fn of(v: &[WindowXY; 3]) -> WindowBounds {
        let mut b = WindowBounds { x_lo: v[0][0], x_hi: v[0][0], y_lo: v[0][1], y_hi: v[0][1] };
        for &[x, y] in &v[1..] {
            b.x_lo = if x < b.x_lo { x } else { b.x_lo };
            b.x_hi = if x > b.x_hi { x } else { b.x_hi };
            b.y_lo = if y < b.y_lo { y } else { b.y_lo };
            b.y_hi = if y > b.y_hi { y } else { b.y_hi };
        }
        b
    }
}

/// The largest |x| and raster y for which [`certainly_draws_nothing`] is worked out.
const REJECT_REACH: f32 = 65_536.0;

/// Columns are looked at in boxes narrower than this (pixels), and centres in boxes narrower
/// and lower: every edge's |dx| is then below 2, which the margin assumes, and there are few
/// centres near the box.
const SMALL_BOX: f32 = 2.0;

/// A bound on the relative rounding of an edge function or an area computed in f32 from the
/// raster coordinates (two differences, two products and a difference, each rounding by
/// 2^-24 of its terms at most, about 4 * 2^-24 in all; 2^-20 leaves room for the rounding of
/// the bound itself).
const F32_SLACK: f32 = 1.0 / 1_048_576.0;

/// Whether the triangle `v` (window coordinates; `b` its box), in a framebuffer `height` rows
/// high, certainly draws no pixel in any clip rectangle: no row centre in reach of its box, no
/// column centre, or each of the one or two centres near a box under two pixels across
/// outside an edge by more than the margin. `false` says nothing.
///
/// Why it is safe, in raster space (x as it is, y = `height` - window y, rounded in f32 as the
/// band job and `to_raster` round it: the rasterizer's own coordinates), for a box with raster
/// y in [1/2, 2^16] and |x| < 2^16 (anything else is kept). Let t, m, b be the sorted
/// vertices' `top_y`, `mid_y`, `bottom_y` (raster y - 1/2).
/// - Rows: every raster y is at least 1/2 and below 2^23, so raster y - 1/2 is exact and, as
///   `height - y` falls as y grows, t and b are exactly `top` - 1/2 and `bottom` - 1/2 below.
///   With s = ceil(t), both `m - s` and `b - ceil(m)` are exact too (multiples of the larger
///   operand's ulp, or of 2^-24 below 1, no larger than it), so the first half covers rows
///   s..ceil(m) and the second ceil(m)..ceil(b) (the long edge's advanced start is ceil(m)):
///   every row i drawn has t <= i < b, and every edge's crossing is taken at a row within its
///   own y extent. No integer in [t, b] means no row.
/// - Columns: a pixel c drawn (c >= 0 after clipping) has `trunc(L) <= c < trunc(R)` for its
///   row's left and right crossings L and R (x + 1/2 as the edges compute it), which gives
///   L < c + 1 <= R. Exactly, a crossing within its edge's y extent is where the edge meets the
///   row; the f32 steps (x + 1/2, dx, dy, dx/dy, start_y - top_y, two products, two or three
///   sums) move it by at most 2^-24 (4 |x|max + 2 + 20 |dx|), under a third of the margin
///   `m` = 2^-16 + (|x|max + 1) 2^-18 when |dx| < 2. So a drawn pixel's centre lies less than
///   `m` outside the exact triangle's row (horizontally), and so inside the box widened by
///   `m`: no such centre, no pixel.
/// - Centres: the triangle is the intersection of its edges' half-planes, and at a centre P's
///   row its exact row is [the largest left bound, the smallest right bound] of the sloped
///   edges. An edge k with s E_k(P) < -m |dy_k| (s the sign of the area, E_k the edge
///   function, |E_k| / |dy_k| P's horizontal distance to the edge's line) has P more than `m`
///   outside that bound, so P is not drawn; for a level edge (dy = 0) it puts P above or
///   below the triangle, so not in a drawn row. The f32 values round by less than
///   [`F32_SLACK`] of their terms, which the test adds to the margin; the area must exceed
///   its own rounding so that s is right.
/// - A NaN coordinate gives a NaN area, for which nothing is drawn, so a box that skipped it
///   is right too; infinities fail the range test.
#[inline(always)]
pub(crate) fn certainly_draws_nothing(v: &[WindowXY; 3], b: &WindowBounds, height: f32) -> bool {
    let (wide, tall) = (b.x_hi - b.x_lo, b.y_hi - b.y_lo);
    // A box a pixel or more across both ways and two or more one way (the common case outside
    // fine tessellations) is kept after the fewest operations (keeping needs no proof).
    if wide >= 1.0 && tall >= 1.0 && (wide >= SMALL_BOX || tall >= SMALL_BOX) {
        return false;
    }
    let (top, bottom) = (height - b.y_hi, height - b.y_lo);
    if !(top >= 0.5 && bottom < REJECT_REACH && b.x_lo > -REJECT_REACH && b.x_hi < REJECT_REACH) {
        return false;
    }
    // Exact (see above); `ceil` and `floor` are one instruction each where the caller is
    // compiled for AVX2.
    let (first_row, last_row) = ((top - 0.5).ceil(), (bottom - 0.5).floor());
    if !(first_row <= last_row) {
        return true;
    }
    if !(wide < SMALL_BOX) {
        return false;
    }
    let reach = if b.x_hi > -b.x_lo { b.x_hi } else { -b.x_lo };
    let margin = 1.0 / 65_536.0 + (reach + 1.0) * (1.0 / 262_144.0);
    // The columns' ends round by an ulp of |x|max at most, under a hundredth of the margin:
    // widened by an eighth of it, they take in every centre the margin does.
    let widened = margin * 1.125;
    let first_column = (b.x_lo - widened - 0.5).ceil().max(0.0);
    let last_column = (b.x_hi + widened - 0.5).floor();
    if !(first_column <= last_column) {
        return true;
    }
    // Four centres (two rows of two) are not looked at: far fewer of such triangles draw
    // nothing than of those with one or two, and testing them cost more than it saved
    // (docs/performance.md).
    let (more_rows, more_columns) = (last_row - first_row, last_column - first_column);
    if !(tall < SMALL_BOX && more_rows + more_columns <= 1.0) {
        return false;
    }
    let first = (first_column + 0.5, first_row + 0.5);
    far_outside_an_edge(v, height, first, (more_columns, more_rows), margin)
}

/// Whether the centres `first` and `first + more` (raster space; `more` is (0, 0), (1, 0) or
/// (0, 1)) each lie outside some edge of the triangle `v` by more than `margin` (see
/// [`certainly_draws_nothing`]), counting the rounding of the edge functions; `false` for a
/// triangle too close to flat for the sign of its area to be sure. The three edges are three
/// SIMD lanes (the fourth a null edge, never far from anything).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn far_outside_an_edge(v: &[WindowXY; 3], height: f32, first: (f32, f32), more: (f32, f32), margin: f32) -> bool {
    use std::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86_64.
    unsafe {
        // Edge k runs from vertex k (x, y) by (dx, dy) to vertex k + 1.
        let x = _mm_setr_ps(v[0][0], v[1][0], v[2][0], 0.0);
        let y = _mm_setr_ps(height - v[0][1], height - v[1][1], height - v[2][1], 0.0);
        const NEXT: i32 = 0b11_00_10_01; // lanes 1, 2, 0, 3
        let dx = _mm_sub_ps(_mm_shuffle_ps::<NEXT>(x, x), x);
        let dy = _mm_sub_ps(_mm_shuffle_ps::<NEXT>(y, y), y);
        let [dx0, _, dx2, _]: [f32; 4] = std::mem::transmute(dx);
        let [dy0, _, dy2, _]: [f32; 4] = std::mem::transmute(dy);
        // The area from vertex 0, by edge 0 and the reversed edge 2.
        let (left, right) = (dx2 * dy0, dx0 * dy2);
        let area = left - right;
        if !(area.abs() > F32_SLACK * (left.abs() + right.abs())) {
            return false;
        }
        let sign_bit = _mm_set1_ps(-0.0);
        // Inside is where every edge function, its sign flipped by the area's, is >= 0.
        let sign = _mm_and_ps(_mm_set1_ps(area), sign_bit);
        let margin_dy = _mm_mul_ps(_mm_set1_ps(margin), _mm_andnot_ps(sign_bit, dy));
        let edges = Edges { x, y, dx, dy, sign, margin_dy };
        // Both centres (one twice when there is one), without a branch between them.
        let last = (first.0 + more.0, first.1 + more.1);
        (edges.far_from(first.0, first.1) != 0) & (edges.far_from(last.0, last.1) != 0)
    }
}

/// Elsewhere only the box decides.
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn far_outside_an_edge(_: &[WindowXY; 3], _: f32, _: (f32, f32), _: (f32, f32), _: f32) -> bool {
    false
}

/// A triangle's edges in SIMD lanes, for [`far_outside_an_edge`].
#[cfg(target_arch = "x86_64")]
struct Edges {
    x: std::arch::x86_64::__m128,
    y: std::arch::x86_64::__m128,
    dx: std::arch::x86_64::__m128,
    dy: std::arch::x86_64::__m128,
    /// The area's sign bit in every lane.
    sign: std::arch::x86_64::__m128,
    /// The margin times each |dy|.
    margin_dy: std::arch::x86_64::__m128,
}

#[cfg(target_arch = "x86_64")]
impl Edges {
    /// The lanes of the edges that the centre (x, y) lies far outside of, as a bit mask.
    #[inline(always)]
    fn far_from(&self, cx: f32, cy: f32) -> i32 {
        use std::arch::x86_64::*;
        // SAFETY: SSE2 is part of x86_64.
        unsafe {
            let sign_bit = _mm_set1_ps(-0.0);
            let abs = |a: __m128| _mm_andnot_ps(sign_bit, a);
            let along = _mm_mul_ps(self.dx, _mm_sub_ps(_mm_set1_ps(cy), self.y));
            let across = _mm_mul_ps(self.dy, _mm_sub_ps(_mm_set1_ps(cx), self.x));
            let e = _mm_xor_ps(_mm_sub_ps(along, across), self.sign);
            let slack = _mm_add_ps(self.margin_dy, _mm_mul_ps(_mm_set1_ps(F32_SLACK), _mm_add_ps(abs(along), abs(across))));
            _mm_movemask_ps(_mm_cmplt_ps(e, _mm_xor_ps(slack, sign_bit)))
        }
    }
}

/// Elsewhere nothing is dropped here.
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn far_outside_an_edge(_: &[WindowXY; 3], _: f32, _: [(f32, f32); 2], _: f32) -> bool {
    false
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::triangle::tests::coordinate;
    use crate::raster::{ColorShader, FragmentOps, Framebuffer, Primitive, RasterVertex, Rasterizer, Shading};

    fn positions(v: &[RasterVertex; 3]) -> [WindowXY; 3] {
        v.each_ref().map(|p| [p.x, p.y])
    }

    fn random(mut seed: u32) -> impl FnMut() -> f32 {
        move || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 8) as f32 / (1u32 << 24) as f32
        }
    }

    fn vertex(x: f32, y: f32) -> RasterVertex {
        RasterVertex { x, y, z: 0.5, inv_w: 1.0, varyings: [1.0; crate::raster::MAX_VARYINGS] }
    }

    /// Random small triangles and slivers, many with an edge through or next to a pixel
    /// centre, all over the reach (a small frame, and x and y out to 2^16); the dropped ones
    /// are drawn into an empty framebuffer, which must stay empty.
    #[test]
    fn triangles_said_to_draw_nothing_draw_nothing() {
        let mut rnd = random(11);
        let ops = FragmentOps::default();
        let prim = Primitive { varying_count: 4, shading: Shading::Smooth, ops: &ops };
        let mut r = Rasterizer::new();
        for (w, h) in [(24, 24), (65_536, 3), (3, 65_536)] {
            let (mut dropped, mut tried) = (0, 0);
            let mut all_dropped = Framebuffer::new(w, h);
            for i in 0..150_000 {
                let (cx, cy) = (1.0 + rnd() * (w as f32 - 2.0), 1.0 + rnd() * (h as f32 - 2.0));
                // Tiny, small, under two pixels, slivers thin in x or in y, and points.
                let (reach_x, reach_y) = [(1.0, 1.0), (1.9, 1.9), (0.6, 0.6), (0.05, 0.05), (30.0, 0.5), (0.5, 30.0), (1e-5, 1e-5)][i % 7];
                let mut v = [0; 3].map(|_| vertex(coordinate(&mut rnd, cx, reach_x), coordinate(&mut rnd, cy, reach_y)));
                if i % 3 == 0 {
                    // Two vertices either side of a pixel centre, on a line through it.
                    let (px, py) = (cx.floor() + 0.5, cy.floor() + 0.5);
                    let (dx, dy) = ((rnd() - 0.5) * reach_x.min(1.5), (rnd() - 0.5) * reach_y.min(1.5));
                    (v[0].x, v[0].y, v[1].x, v[1].y) = (px + dx, py + dy, px - dx * 0.5, py - dy * 0.5);
                }
                tried += 1;
                if certainly_draws_nothing(&positions(&v), &WindowBounds::of(&positions(&v)), h as f32) {
                    dropped += 1;
                    r.triangle(&mut all_dropped, &v, &prim, &ColorShader);
                }
            }
            all_dropped.finish();
            let drawn = all_dropped.color.iter().filter(|&&c| c != [0; 4]).count();
            assert_eq!(drawn, 0, "{w}x{h}: pixels drawn by triangles said to draw nothing");
            assert!(dropped * 5 > tried, "{w}x{h}: only {dropped} of {tried} dropped");
        }
    }

    /// How many pixel centres lie in the box `b` widened by 2^-14 (raster rows of a frame
    /// `height` high), for boxes under two pixels across.
    fn centres_near(b: &WindowBounds, height: f32) -> usize {
        let (lo, hi) = (f64::from(height - b.y_hi) - 0.5, f64::from(height - b.y_lo) - 0.5);
        let rows = (hi.floor() - lo.ceil() + 1.0).max(0.0);
        let e = 1.0 / 16_384.0;
        let columns = ((f64::from(b.x_hi) + e - 0.5).floor() - (f64::from(b.x_lo) - e - 0.5).ceil() + 1.0).max(0.0);
        (rows * columns) as usize
    }

    /// Of random triangles under a pixel and a half across with one or two centres near them
    /// (not made to pass close to centres), nearly every one that draws nothing (drawn alone)
    /// is dropped: the margins are small.
    #[test]
    fn nearly_every_small_triangle_that_draws_nothing_is_dropped() {
        let mut rnd = random(5);
        let ops = FragmentOps::default();
        let prim = Primitive { varying_count: 4, shading: Shading::Smooth, ops: &ops };
        let mut r = Rasterizer::new();
        let (mut few, mut empty, mut dropped) = (0, 0, 0);
        for _ in 0..20_000 {
            let (cx, cy) = (2.0 + rnd() * 8.0, 2.0 + rnd() * 8.0);
            let v = [0; 3].map(|_| vertex(cx + rnd() * 1.5, cy + rnd() * 1.5));
            let b = WindowBounds::of(&positions(&v));
            if centres_near(&b, 12.0) > 2 {
                continue;
            }
            few += 1;
            let mut alone = Framebuffer::new(12, 12);
            r.triangle(&mut alone, &v, &prim, &ColorShader);
            alone.finish();
            let draws_nothing = alone.color.iter().all(|&c| c == [0; 4]);
            let drops = certainly_draws_nothing(&positions(&v), &b, 12.0);
            assert!(draws_nothing || !drops, "{v:?} dropped, but it draws");
            (empty, dropped) = (empty + draws_nothing as u32, dropped + drops as u32);
        }
        assert!(few > 15_000 && empty * 4 > few && dropped * 1000 > empty * 995, "{dropped} dropped; {empty} of {few} with few centres draw nothing");
    }

    #[test]
    fn triangles_over_a_centre_flat_or_out_of_reach_are_kept() {
        let keeps = |p: [(f32, f32); 3], height: f32| {
            let v = p.map(|(x, y)| [x, y]);
            !certainly_draws_nothing(&v, &WindowBounds::of(&v), height)
        };
        // Window (3.5, 5.5) is the centre of pixel (3, 5), raster y 4.5 in 10 rows.
        assert!(keeps([(3.3, 5.3), (3.8, 5.4), (3.5, 5.9)], 10.0));
        assert!(keeps([(3.4, 5.4), (3.6, 5.4), (3.5, 5.6)], 10.0));
        // Next to it, on every side, by the box or by an edge.
        assert!(!keeps([(3.6, 5.4), (3.9, 5.4), (3.7, 5.6)], 10.0));
        assert!(!keeps([(3.4, 5.6), (3.6, 5.6), (3.5, 5.9)], 10.0));
        assert!(!keeps([(3.55, 5.3), (3.9, 5.4), (3.6, 5.9)], 10.0));
        // Four centres near, each outside an edge (a sliver between them): not looked into.
        assert!(keeps([(3.3, 5.1), (4.7, 6.5), (4.75, 6.52)], 10.0));
        // Its centre exactly on an edge: kept whichever way the rasterizer breaks the tie.
        assert!(keeps([(3.5, 5.0), (3.5, 6.0), (4.2, 5.5)], 10.0));
        assert!(keeps([(3.5, 5.0), (3.5, 6.0), (2.8, 5.5)], 10.0));
        // Flat (on one line through the centre), boxes two pixels across with a centre
        // inside, raster y above 1/2, far coordinates, NaN, infinite.
        assert!(keeps([(3.0, 5.0), (3.25, 5.25), (3.75, 5.75)], 10.0));
        assert!(keeps([(3.0, 5.3), (5.1, 5.4), (3.6, 5.9)], 10.0));
        assert!(keeps([(3.55, 9.8), (3.9, 9.8), (3.6, 9.9)], 10.0));
        assert!(keeps([(70_000.55, 5.3), (70_000.9, 5.4), (70_000.6, 5.9)], 10.0));
        assert!(keeps([(f32::NAN, 5.3), (3.9, 5.4), (3.6, 5.9)], 10.0));
        assert!(keeps([(3.4, 5.3), (f32::NAN, 5.4), (3.6, 5.9)], 10.0));
        assert!(keeps([(f32::INFINITY, 5.4), (3.9, 5.4), (3.7, 5.6)], 10.0));
    }
}
