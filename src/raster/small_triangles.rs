//! Dropping small triangles that cover no pixel centre before they are queued.
//!
//! In a finely tessellated scene most triangles are smaller than a pixel, and a third of those
//! the queue keeps (their box holds a pixel centre, so [`misses_every_pixel_centre`] cannot drop
//! them) still draw nothing. Each costs a queue entry and a band job's set-up before the set-up
//! finds no span. [`misses_every_centre_near`] tests the one or two pixel centres near such a
//! triangle's box against its edges instead, with a margin that covers how far the
//! rasterizer's f32 edge walk may stray, so that it drops only triangles that certainly draw
//! nothing.
//!
//! [`misses_every_pixel_centre`]: super::triangle::misses_every_pixel_centre

use super::triangle::{WindowBounds, REJECT_REACH};
use super::RasterVertex;

/// Boxes narrower and lower than this (pixels) are looked into: every edge's |dx| is then
/// below 2, which the margin below assumes, and there are few centres near the box.
const SMALL_BOX: f32 = 2.0;

/// The most pixel centres looked at. Each costs about a dozen instructions; with more, the
/// triangles are seldom empty (in the bench's `fine` scene 55% of the queued triangles with one
/// centre near them draw nothing, 40% with two, 21% with four).
const MOST_CENTRES: i64 = 2;

/// A bound on the relative rounding of an edge function or an area computed in f32 from the
/// raster coordinates (two differences, two products and a difference, each rounding by
/// 2^-24 of its terms at most, about 4 * 2^-24 in all; 2^-20 leaves room for the rounding of
/// the bound itself).
const F32_SLACK: f32 = 1.0 / 1_048_576.0;

/// Whether the triangle `v` (window coordinates; `b` its box) certainly draws no pixel, in a
/// framebuffer `height` rows high, looked at through the pixel centres near its box; `false`
/// says nothing (a box two pixels or more across, more than [`MOST_CENTRES`] centres near it,
/// coordinates out of reach, a nearly flat triangle).
///
/// Why it is safe, in raster space (x as it is, y = `height` - window y, rounded in f32 as the
/// band job rounds it: these are the rasterizer's own coordinates), with the reach of
/// [`misses_every_pixel_centre`] (raster y in [1/2, 2^16], |x| < 2^16):
/// - Rows: a pixel in row i is drawn only if t <= i + 1/2 < b for the triangle's top and
///   bottom raster y t and b (shown there), so only in the rows [`candidates`] takes.
/// - Columns: in such a row, the rasterizer's two edge crossings (the row's left and right
///   x) stray from the exact ones by at most 2^-24 (4 |x|max + 2 + 20 |dx|) (also shown there),
///   under a third of the margin `m` = 2^-16 + (|x|max + 1) 2^-18 with |dx| < 2. A pixel whose
///   centre X lies more than `m` left of the exact row's left end, or more than `m` right of
///   its right end, is not drawn. Centres outside the box widened by `m` are such, and so are
///   those left of 0 (clipped), so only the others are candidates.
/// - A candidate centre P: the triangle is the intersection of its edges' half-planes, and
///   at P's row its exact row is [the largest left bound, the smallest right bound] of the
///   sloped edges. An edge k with s E_k(P) < -m |dy_k| (s the sign of the area, E_k the edge
///   function, |E_k| / |dy_k| P's horizontal distance to the edge's line) has P more than `m`
///   outside that bound, so P is not drawn; for a level edge (dy = 0) it puts P above or
///   below the triangle, so not in a drawn row. The f32 values round by less than
///   [`F32_SLACK`] of their terms, which the test adds to the margin; the area must exceed
///   its own rounding so that s is right.
///
/// [`misses_every_pixel_centre`]: super::triangle::misses_every_pixel_centre
#[inline(always)]
pub(crate) fn misses_every_centre_near(v: [&RasterVertex; 3], b: &WindowBounds, height: f32) -> bool {
    if !(b.x_hi - b.x_lo < SMALL_BOX && b.y_hi - b.y_lo < SMALL_BOX) {
        return false;
    }
    // As the band job and `to_raster` flip them; the box's rows are its vertices' (the flip
    // rounds monotonically).
    let (top, bottom) = (height - b.y_hi, height - b.y_lo);
    if !(top >= 0.5 && bottom < REJECT_REACH && b.x_lo > -REJECT_REACH && b.x_hi < REJECT_REACH) {
        return false;
    }
    let reach = if b.x_hi > -b.x_lo { b.x_hi } else { -b.x_lo };
    let margin = 1.0 / 65_536.0 + (reach + 1.0) * (1.0 / 262_144.0);
    match candidates(b, top, bottom, margin) {
        Near::Nothing => true,
        Near::TooMany => false,
        Near::Centres(centres) => far_outside_an_edge(v, height, centres, margin),
    }
}

/// The pixel centres near a box.
enum Near {
    Nothing,
    /// Raster x and y of one or two centres (one twice).
    Centres([(f32, f32); 2]),
    /// More than [`MOST_CENTRES`].
    TooMany,
}

/// The pixel centres (raster x, y) that a drawn pixel of a triangle with box `b`, raster rows
/// `top` to `bottom` (inside the reach), could have.
#[inline(always)]
fn candidates(b: &WindowBounds, top: f32, bottom: f32, margin: f32) -> Near {
    // `top` - 1/2 and `bottom` - 1/2 are exact (see `misses_every_pixel_centre`). The columns'
    // ends round by an ulp of |x|max at most, under a hundredth of the margin: widened by an
    // eighth of it, they take in every centre the margin does.
    let widened = margin * 1.125;
    // (`ceil` and `floor` are one instruction each where the caller is compiled for AVX2.)
    let (first_row, last_row) = ((top - 0.5).ceil(), (bottom - 0.5).floor());
    let first_column = (b.x_lo - widened - 0.5).ceil().max(0.0);
    let last_column = (b.x_hi + widened - 0.5).floor();
    let (rows, columns) = (last_row - first_row + 1.0, last_column - first_column + 1.0);
    if !(rows > 0.0 && columns > 0.0) {
        return Near::Nothing;
    }
    if rows * columns > MOST_CENTRES as f32 {
        return Near::TooMany;
    }
    let first = (first_column + 0.5, first_row + 0.5);
    // The second column or row, or the first centre again.
    let second = (first.0 + (columns - 1.0), first.1 + (rows - 1.0));
    Near::Centres([first, second])
}

/// Whether each of the two `centres` (raster space) lies outside some edge of the triangle
/// `v` by more than `margin` (see [`misses_every_centre_near`]), counting the rounding of the
/// edge functions; `false` for a triangle too close to flat for the sign of its area to be
/// sure. The three edges are three SIMD lanes (the fourth a null edge, never far from
/// anything), both centres tested without a branch between them.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn far_outside_an_edge(v: [&RasterVertex; 3], height: f32, centres: [(f32, f32); 2], margin: f32) -> bool {
    use std::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86_64.
    unsafe {
        // Edge k runs from vertex k (x, y) by (dx, dy) to vertex k + 1.
        let x = _mm_setr_ps(v[0].x, v[1].x, v[2].x, 0.0);
        let y = _mm_setr_ps(height - v[0].y, height - v[1].y, height - v[2].y, 0.0);
        const NEXT: i32 = 0b11_00_10_01; // lanes 1, 2, 0, 3
        let dx = _mm_sub_ps(_mm_shuffle_ps::<NEXT>(x, x), x);
        let dy = _mm_sub_ps(_mm_shuffle_ps::<NEXT>(y, y), y);
        let [dx0, _, dx2, _]: [f32; 4] = std::mem::transmute(dx);
        let [dy0, _, dy2, _]: [f32; 4] = std::mem::transmute(dy);
        // The area from vertex 0, by edge 0 and the reversed edge 2.
        let (first, second) = (dx2 * dy0, dx0 * dy2);
        let area = first - second;
        if !(area.abs() > F32_SLACK * (first.abs() + second.abs())) {
            return false;
        }
        let sign_bit = _mm_set1_ps(-0.0);
        // Inside is where every edge function, its sign flipped by the area's, is >= 0.
        let sign = _mm_and_ps(_mm_set1_ps(area), sign_bit);
        let abs = |a: __m128| _mm_andnot_ps(sign_bit, a);
        let margin_dy = _mm_mul_ps(_mm_set1_ps(margin), abs(dy));
        let edges = Edges { x, y, dx, dy, sign, margin_dy };
        (edges.far_from(centres[0]) != 0) & (edges.far_from(centres[1]) != 0)
    }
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
    fn far_from(&self, (cx, cy): (f32, f32)) -> i32 {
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
fn far_outside_an_edge(_: [&RasterVertex; 3], _: f32, _: [(f32, f32); 2], _: f32) -> bool {
    false
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::{ColorShader, FragmentOps, Framebuffer, Primitive, Rasterizer, Shading};

    fn random(mut seed: u32) -> impl FnMut() -> f32 {
        move || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 8) as f32 / (1u32 << 24) as f32
        }
    }

    fn vertex(x: f32, y: f32) -> RasterVertex {
        RasterVertex { x, y, z: 0.5, inv_w: 1.0, varyings: [1.0; crate::raster::MAX_VARYINGS] }
    }

    /// The centre of a pixel with a random small nudge: often a few ulps off a centre, a
    /// boundary or a point straight between them, where a wrong drop would show.
    fn near(rnd: &mut impl FnMut() -> f32, at: f32, reach: f32) -> f32 {
        let x = at + (rnd() - 0.5) * reach;
        let ulps = (rnd() * 4.0) as u32;
        let up = rnd() < 0.5;
        let nudge = |x: f32| f32::from_bits(if up { x.to_bits() + ulps } else { x.to_bits().saturating_sub(ulps) });
        match (rnd() * 5.0) as u32 {
            0 => nudge(x.floor() + 0.5),
            1 => nudge(x.round()),
            2 => nudge(x.floor() + 0.25),
            _ => x,
        }
    }

    /// Random triangles under two pixels across, many with an edge through or next to a pixel
    /// centre, all over the reach (a small frame, and x and y out to 2^16); the dropped ones
    /// are drawn into an empty framebuffer, which must stay empty.
    #[test]
    fn triangles_dropped_near_their_centres_draw_nothing() {
        let mut rnd = random(11);
        let ops = FragmentOps::default();
        let prim = Primitive { varying_count: 4, shading: Shading::Smooth, ops: &ops };
        let mut r = Rasterizer::new();
        for (w, h) in [(24, 24), (65_536, 3), (3, 65_536)] {
            let (mut dropped, mut tried) = (0, 0);
            let mut all_dropped = Framebuffer::new(w, h);
            for i in 0..100_000 {
                let (cx, cy) = (1.0 + rnd() * (w as f32 - 2.0), 1.0 + rnd() * (h as f32 - 2.0));
                let reach = [1.0, 1.9, 0.6, 0.05][i % 4];
                let mut v = [0; 3].map(|_| vertex(near(&mut rnd, cx, reach), near(&mut rnd, cy, reach)));
                if i % 3 == 0 {
                    // Two vertices either side of a pixel centre, on a line through it.
                    let (px, py) = (cx.floor() + 0.5, cy.floor() + 0.5);
                    let (dx, dy) = ((rnd() - 0.5) * 1.5, (rnd() - 0.5) * 1.5);
                    (v[0].x, v[0].y, v[1].x, v[1].y) = (px + dx, py + dy, px - dx * 0.5, py - dy * 0.5);
                }
                tried += 1;
                if misses_every_centre_near(v.each_ref(), &WindowBounds::of(&v), h as f32) {
                    dropped += 1;
                    r.triangle(&mut all_dropped, &v, &prim, &ColorShader);
                }
            }
            all_dropped.finish();
            let drawn = all_dropped.color.iter().filter(|&&c| c != [0; 4]).count();
            assert_eq!(drawn, 0, "{w}x{h}: pixels drawn by triangles said to miss every centre");
            assert!(dropped * 10 > tried, "{w}x{h}: only {dropped} of {tried} dropped");
        }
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
            let b = WindowBounds::of(&v);
            if !matches!(candidates(&b, 12.0 - b.y_hi, 12.0 - b.y_lo, 1.0 / 16_384.0), Near::Centres(_)) {
                continue;
            }
            few += 1;
            let mut alone = Framebuffer::new(12, 12);
            r.triangle(&mut alone, &v, &prim, &ColorShader);
            alone.finish();
            let draws_nothing = alone.color.iter().all(|&c| c == [0; 4]);
            let drops = misses_every_centre_near(v.each_ref(), &b, 12.0);
            assert!(draws_nothing || !drops, "{v:?} dropped, but it draws");
            (empty, dropped) = (empty + draws_nothing as u32, dropped + drops as u32);
        }
        assert!(few > 5_000 && empty * 4 > few && dropped * 1000 > empty * 995, "{dropped} dropped; {empty} of {few} with few centres draw nothing");
    }

    #[test]
    fn triangles_over_a_centre_flat_or_out_of_reach_are_kept() {
        let keeps = |p: [(f32, f32); 3], height: f32| {
            let v = p.map(|(x, y)| vertex(x, y));
            !misses_every_centre_near(v.each_ref(), &WindowBounds::of(&v), height)
        };
        // Window (3.5, 5.5) is the centre of pixel (3, 5), raster y 4.5 in 10 rows.
        assert!(keeps([(3.3, 5.3), (3.8, 5.4), (3.5, 5.9)], 10.0));
        // Next to it, on both sides of each edge.
        assert!(!keeps([(3.55, 5.3), (3.9, 5.4), (3.6, 5.9)], 10.0));
        assert!(!keeps([(3.0, 5.6), (4.0, 5.6), (3.5, 6.2)], 10.0));
        // Its centre exactly on an edge: kept whichever way the rasterizer breaks the tie.
        assert!(keeps([(3.5, 5.0), (3.5, 6.0), (4.2, 5.5)], 10.0));
        assert!(keeps([(3.5, 5.0), (3.5, 6.0), (2.8, 5.5)], 10.0));
        // Flat (all on one line), a box two pixels wide, out of reach, NaN, infinite.
        assert!(keeps([(3.0, 5.0), (3.25, 5.25), (3.75, 5.75)], 10.0));
        assert!(keeps([(3.55, 5.3), (5.6, 5.4), (3.6, 5.9)], 10.0));
        assert!(keeps([(70_000.55, 5.3), (70_000.9, 5.4), (70_000.6, 5.9)], 10.0));
        assert!(keeps([(3.55, 9.8), (3.9, 9.8), (3.6, 9.9)], 10.0));
        assert!(keeps([(f32::NAN, 5.3), (3.9, 5.4), (3.6, 5.9)], 10.0));
        assert!(keeps([(3.55, f32::INFINITY), (3.9, 5.4), (3.6, 5.9)], 10.0));
    }
}
