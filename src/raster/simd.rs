//! The fast span path's per-lane arithmetic written with x86 SIMD instructions: SSE2 (which
//! every x86_64 has) for groups of 4 lanes, AVX2 for groups of 8 (only ever reached from the
//! span loop compiled for AVX2, see `fragment_loop.rs`). Left to itself the compiler turned these loops
//! into scalar code and shuffles; written out they are a handful of instructions per group.
//!
//! Every function computes, lane by lane, exactly the IEEE operations of its scalar version in
//! `fragment_loop.rs` (the same products and sums in the same order, no FMA; `max`/`min` pick the
//! second operand on NaN, as the scalar `if a > b { a } else { b }` does), so the bits are
//! the same whichever version runs. Other lane counts and other CPUs use the scalar versions.

use super::fragment_loop::Lanes;
use super::planes::Plane;
use super::triangle::PlaneGeometry;

#[cfg(target_arch = "x86_64")]
use std::arch::x86_64::*;

/// The value of `plane` at the lanes of a group starting at the even column `x`, in a row whose
/// quad-row term is `row_term`; `None` when there is no SIMD version for `L` lanes.
#[inline(always)]
pub(crate) fn plane_lanes<const BOTTOM: bool, const L: usize>(plane: &Plane, x: i32, row_term: f32) -> Option<Lanes<L>> {
    #[cfg(target_arch = "x86_64")]
    {
        if L == 4 {
            // SAFETY: SSE2 is part of x86_64.
            let v = unsafe { sse2::plane::<BOTTOM>(plane, x, row_term) };
            return Some(cast(v));
        }
        if L == 8 {
            // SAFETY: 8-lane groups only run in the span loop compiled for AVX2, which is only
            // called when the CPU has it.
            let v = unsafe { avx2::plane::<BOTTOM>(plane, x, row_term) };
            return Some(cast(v));
        }
    }
    None
}

/// The value of `plane` at both rows of a quad-row group starting at the even column `x`:
/// lanes `0..L/2` are the top row's pixels (as [`plane_lanes`] gives them), the lanes after
/// them the bottom row's, each its top neighbour plus `dady`. `None` without a SIMD version.
#[inline(always)]
pub(crate) fn quad_row_plane_lanes<const L: usize>(plane: &Plane, x: i32, row_term: f32) -> Option<Lanes<L>> {
    #[cfg(target_arch = "x86_64")]
    {
        if L == 4 {
            // SAFETY: SSE2 is part of x86_64.
            return Some(cast(unsafe { sse2::quad_plane(plane, x, row_term) }));
        }
        if L == 8 {
            // SAFETY: as in `plane_lanes`.
            return Some(cast(unsafe { avx2::quad_row_plane(plane, x, row_term) }));
        }
    }
    None
}

/// `fragment_depth_to_u24` on every lane; `None` without a SIMD version.
#[inline(always)]
pub(crate) fn depth_lanes<const L: usize>(z: &Lanes<L>) -> Option<[u32; L]> {
    #[cfg(target_arch = "x86_64")]
    {
        if L == 4 {
            // SAFETY: as in `plane_lanes`.
            return Some(cast(unsafe { sse2::depth(cast(*z)) }));
        }
        if L == 8 {
            // SAFETY: as in `plane_lanes`.
            return Some(cast(unsafe { avx2::depth(cast(*z)) }));
        }
    }
    let _ = z;
    None
}

/// `channel_to_u8` on every lane of the four channels, packed as RGBA bytes; `None` without a
/// SIMD version.
#[inline(always)]
pub(crate) fn packed_colors<const L: usize>(rgba: &[Lanes<L>; 4]) -> Option<[u32; L]> {
    #[cfg(target_arch = "x86_64")]
    {
        if L == 4 {
            // SAFETY: as in `plane_lanes`.
            return Some(cast(unsafe { sse2::pack(rgba.map(|c| cast(c))) }));
        }
        if L == 8 {
            // SAFETY: as in `plane_lanes`.
            return Some(cast(unsafe { avx2::pack(rgba.map(|c| cast(c))) }));
        }
    }
    let _ = rgba;
    None
}

/// Four planes through the premultiplied values `values[k][i] * weights[k]` at the sorted
/// vertices k, as [`PlaneGeometry::plane_through`] computes each; `None` without a SIMD
/// version.
#[inline(always)]
pub(crate) fn planes_through(g: &PlaneGeometry, values: [&[f32]; 3], weights: [f32; 3]) -> Option<[Plane; 4]> {
    #[cfg(target_arch = "x86_64")]
    {
        // SAFETY: SSE2 is part of x86_64; each slice holds four values (checked).
        if values.iter().all(|v| v.len() == 4) {
            return Some(unsafe { sse2::planes_through(g, values, weights) });
        }
    }
    let _ = (g, values, weights);
    None
}

/// The planes through two values at the sorted vertices, `values[k] = [a, b]` at vertex k:
/// [`PlaneGeometry::plane_through`] for both at once, in two lanes.
#[inline(always)]
pub(crate) fn two_planes_through(g: &PlaneGeometry, values: [[f32; 2]; 3]) -> [Plane; 2] {
    #[cfg(target_arch = "x86_64")]
    {
        // SAFETY: SSE2 is part of x86_64.
        unsafe {
            let [v0, v1, v2] = values.map(|[a, b]| _mm_setr_ps(a, b, 0.0, 0.0));
            let [first, second, ..] = sse2::planes_of(g, v0, v1, v2);
            return [first, second];
        }
    }
    #[allow(unreachable_code)]
    [0, 1].map(|i| g.plane_through([values[0][i], values[1][i], values[2][i]]))
}

/// The lanes of `v` reordered: lane `j` of the result is lane `order[j]` of `v` (every
/// `order[j] < L`). One permute with AVX2 for 8 lanes (which only the span loop compiled for
/// AVX2 reaches, as in `plane_lanes`); element by element otherwise.
#[inline(always)]
pub(crate) fn permuted_lanes<const L: usize>(v: &[u32; L], order: &[u32; 8]) -> [u32; L] {
    #[cfg(target_arch = "x86_64")]
    {
        if L == 8 {
            // SAFETY: as in `plane_lanes`.
            return cast(unsafe { _mm256_permutevar8x32_epi32(cast(*v), cast(*order)) });
        }
    }
    std::array::from_fn(|j| v[order[j] as usize % L])
}

/// Bit `k` set for each lane `k` of `mask` that is all ones (the others are zero): one
/// instruction for 4 lanes (SSE2) and for 8 (AVX2, as in `plane_lanes`).
#[inline(always)]
pub(crate) fn lane_bits<const L: usize>(mask: &[u32; L]) -> u32 {
    #[cfg(target_arch = "x86_64")]
    {
        if L == 4 {
            // SAFETY: SSE2 is part of x86_64.
            return unsafe { _mm_movemask_ps(cast(*mask)) } as u32;
        }
        if L == 8 {
            // SAFETY: as in `plane_lanes`.
            return unsafe { _mm256_movemask_ps(cast(*mask)) } as u32;
        }
    }
    mask.iter().enumerate().fold(0, |bits, (k, &m)| bits | (m & 1) << k)
}

/// The largest of the lanes `v`: in AVX2 for 8 lanes (as in `plane_lanes`), else one by one.
#[inline(always)]
pub(crate) fn largest_lane<const L: usize>(v: &[u32; L]) -> u32 {
    #[cfg(target_arch = "x86_64")]
    {
        if L == 8 {
            // SAFETY: as in `plane_lanes`.
            return unsafe { avx2::largest(cast(*v)) };
        }
    }
    v.iter().fold(0, |largest, &x| largest.max(x))
}

/// Reinterprets between equally sized plain arrays and vectors (the callers check the lane
/// count first, which makes the sizes equal).
#[inline(always)]
fn cast<A: Copy, B: Copy>(a: A) -> B {
    assert!(std::mem::size_of::<A>() == std::mem::size_of::<B>());
    // SAFETY: same size (checked above, at compile time in effect); both are plain numbers
    // with every bit pattern valid.
    unsafe { std::mem::transmute_copy(&a) }
}

/// The rounding constant of `channel_to_u8`: adding and removing 2^23 rounds to an integer.
const ROUNDER: f32 = 8_388_608.0;

#[cfg(target_arch = "x86_64")]
mod sse2 {
    use super::*;
    use crate::raster::DEPTH_MAX;

    #[inline(always)]
    pub unsafe fn plane<const BOTTOM: bool>(p: &Plane, x: i32, row_term: f32) -> __m128 {
        // Lane k's quad starts at x + (k & !1).
        let quad_x = _mm_cvtepi32_ps(_mm_add_epi32(_mm_set1_epi32(x), _mm_setr_epi32(0, 0, 2, 2)));
        let dadx = _mm_set1_ps(p.dadx);
        let v = _mm_add_ps(_mm_add_ps(_mm_set1_ps(p.a0), _mm_mul_ps(dadx, quad_x)), _mm_set1_ps(row_term));
        let odd = _mm_castsi128_ps(_mm_setr_epi32(0, -1, 0, -1));
        let v = _mm_or_ps(_mm_and_ps(odd, _mm_add_ps(v, dadx)), _mm_andnot_ps(odd, v));
        if BOTTOM { _mm_add_ps(v, _mm_set1_ps(p.dady)) } else { v }
    }

    /// One quad: top-left, top-right, bottom-left, bottom-right.
    #[inline(always)]
    pub unsafe fn quad_plane(p: &Plane, x: i32, row_term: f32) -> __m128 {
        let base = _mm_add_ps(_mm_add_ps(_mm_set1_ps(p.a0), _mm_mul_ps(_mm_set1_ps(p.dadx), _mm_set1_ps(x as f32))), _mm_set1_ps(row_term));
        let right = _mm_castsi128_ps(_mm_setr_epi32(0, -1, 0, -1));
        let v = _mm_or_ps(_mm_and_ps(right, _mm_add_ps(base, _mm_set1_ps(p.dadx))), _mm_andnot_ps(right, base));
        let bottom = _mm_castsi128_ps(_mm_setr_epi32(0, 0, -1, -1));
        _mm_or_ps(_mm_and_ps(bottom, _mm_add_ps(v, _mm_set1_ps(p.dady))), _mm_andnot_ps(bottom, v))
    }

    /// `values` are slices of four (the caller checks).
    #[inline(always)]
    pub unsafe fn planes_through(g: &PlaneGeometry, values: [&[f32]; 3], weights: [f32; 3]) -> [Plane; 4] {
        let [v0, v1, v2] = [0, 1, 2].map(|k| _mm_mul_ps(_mm_loadu_ps(values[k].as_ptr()), _mm_set1_ps(weights[k])));
        planes_of(g, v0, v1, v2)
    }

    /// The planes through the lanes of `v0`, `v1`, `v2` (the values at the sorted vertices),
    /// each lane as [`PlaneGeometry::plane_through`] computes it.
    #[inline(always)]
    pub unsafe fn planes_of(g: &PlaneGeometry, v0: __m128, v1: __m128, v2: __m128) -> [Plane; 4] {
        let bot_da = _mm_sub_ps(v1, v0);
        let maj_da = _mm_sub_ps(v2, v0);
        let a = _mm_sub_ps(_mm_mul_ps(_mm_set1_ps(g.bot_dy), maj_da), _mm_mul_ps(bot_da, _mm_set1_ps(g.maj_dy)));
        let b = _mm_sub_ps(_mm_mul_ps(_mm_set1_ps(g.maj_dx), bot_da), _mm_mul_ps(maj_da, _mm_set1_ps(g.bot_dx)));
        let dadx = _mm_mul_ps(a, _mm_set1_ps(g.one_over_area));
        let dady = _mm_mul_ps(b, _mm_set1_ps(g.one_over_area));
        let a0 = _mm_sub_ps(v0, _mm_add_ps(_mm_mul_ps(dadx, _mm_set1_ps(g.x0)), _mm_mul_ps(dady, _mm_set1_ps(g.y0))));
        let [a0, dadx, dady]: [[f32; 4]; 3] = [cast(a0), cast(dadx), cast(dady)];
        std::array::from_fn(|k| Plane { a0: a0[k], dadx: dadx[k], dady: dady[k] })
    }

    #[inline(always)]
    pub unsafe fn depth(z: __m128) -> __m128i {
        let scaled = _mm_mul_ps(z, _mm_set1_ps(DEPTH_MAX as f32));
        let clamped = _mm_min_ps(_mm_max_ps(scaled, _mm_setzero_ps()), _mm_set1_ps(DEPTH_MAX as f32));
        _mm_cvttps_epi32(clamped)
    }

    #[inline(always)]
    unsafe fn channel(c: __m128) -> __m128i {
        let v = _mm_min_ps(_mm_max_ps(c, _mm_setzero_ps()), _mm_set1_ps(1.0));
        let rounder = _mm_set1_ps(ROUNDER);
        _mm_cvttps_epi32(_mm_sub_ps(_mm_add_ps(_mm_mul_ps(v, _mm_set1_ps(255.0)), rounder), rounder))
    }

    #[inline(always)]
    pub unsafe fn pack(rgba: [__m128; 4]) -> __m128i {
        let [r, g, b, a] = rgba.map(|c| channel(c));
        let rg = _mm_or_si128(r, _mm_slli_epi32::<8>(g));
        let ba = _mm_or_si128(_mm_slli_epi32::<16>(b), _mm_slli_epi32::<24>(a));
        _mm_or_si128(rg, ba)
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::*;
    use crate::raster::DEPTH_MAX;

    #[inline]
    #[target_feature(enable = "avx2")]
    pub unsafe fn largest(v: __m256i) -> u32 {
        let four = _mm_max_epu32(_mm256_castsi256_si128(v), _mm256_extracti128_si256::<1>(v));
        let two = _mm_max_epu32(four, _mm_shuffle_epi32::<0b1110>(four));
        let one = _mm_max_epu32(two, _mm_shuffle_epi32::<0b0001>(two));
        _mm_cvtsi128_si32(one) as u32
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    pub unsafe fn plane<const BOTTOM: bool>(p: &Plane, x: i32, row_term: f32) -> __m256 {
        let quad_x = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(x), _mm256_setr_epi32(0, 0, 2, 2, 4, 4, 6, 6)));
        let dadx = _mm256_set1_ps(p.dadx);
        let v = _mm256_add_ps(_mm256_add_ps(_mm256_set1_ps(p.a0), _mm256_mul_ps(dadx, quad_x)), _mm256_set1_ps(row_term));
        let odd = _mm256_castsi256_ps(_mm256_setr_epi32(0, -1, 0, -1, 0, -1, 0, -1));
        let v = _mm256_blendv_ps(v, _mm256_add_ps(v, dadx), odd);
        if BOTTOM { _mm256_add_ps(v, _mm256_set1_ps(p.dady)) } else { v }
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    pub unsafe fn quad_row_plane(p: &Plane, x: i32, row_term: f32) -> __m256 {
        let top = sse2::plane::<false>(p, x, row_term);
        let bottom = _mm_add_ps(top, _mm_set1_ps(p.dady));
        _mm256_set_m128(bottom, top)
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    pub unsafe fn depth(z: __m256) -> __m256i {
        let scaled = _mm256_mul_ps(z, _mm256_set1_ps(DEPTH_MAX as f32));
        let clamped = _mm256_min_ps(_mm256_max_ps(scaled, _mm256_setzero_ps()), _mm256_set1_ps(DEPTH_MAX as f32));
        _mm256_cvttps_epi32(clamped)
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    unsafe fn channel(c: __m256) -> __m256i {
        let v = _mm256_min_ps(_mm256_max_ps(c, _mm256_setzero_ps()), _mm256_set1_ps(1.0));
        let rounder = _mm256_set1_ps(ROUNDER);
        _mm256_cvttps_epi32(_mm256_sub_ps(_mm256_add_ps(_mm256_mul_ps(v, _mm256_set1_ps(255.0)), rounder), rounder))
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    pub unsafe fn pack(rgba: [__m256; 4]) -> __m256i {
        let [r, g, b, a] = [channel(rgba[0]), channel(rgba[1]), channel(rgba[2]), channel(rgba[3])];
        let rg = _mm256_or_si256(r, _mm256_slli_epi32::<8>(g));
        let ba = _mm256_or_si256(_mm256_slli_epi32::<16>(b), _mm256_slli_epi32::<24>(a));
        _mm256_or_si256(rg, ba)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Floats of many magnitudes and both signs, zeros, NaN and the infinities.
    fn value(state: &mut u32) -> f32 {
        *state ^= *state << 13;
        *state ^= *state >> 17;
        *state ^= *state << 5;
        match *state % 16 {
            0 => 0.0,
            1 => -0.0,
            2 => f32::NAN,
            3 => f32::INFINITY,
            _ => ((*state >> 8) & 0xFFFF) as f32 / 65536.0 - 0.5,
        }
    }

    /// The bits, with every NaN as one: which NaN an operation returns depends on the order the
    /// compiler puts a product's operands in, and no pixel tells NaNs apart (every colour or
    /// depth conversion turns them into 0).
    fn bits(p: &Plane) -> [u32; 3] {
        [p.a0, p.dadx, p.dady].map(|v| if v.is_nan() { f32::NAN.to_bits() } else { v.to_bits() })
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    fn four_planes_at_once_equal_four_planes_one_at_a_time() {
        let mut state = 0x9e37_79b9u32;
        for _ in 0..20_000 {
            let mut next = || value(&mut state) * 2f32.powi((state % 24) as i32 - 12);
            let g = PlaneGeometry { bot_dx: next(), bot_dy: next(), maj_dx: next(), maj_dy: next(), one_over_area: next(), x0: next(), y0: next() };
            let columns: [[f32; 4]; 3] = std::array::from_fn(|_| std::array::from_fn(|_| next()));
            let weights = [next(), next(), next()];
            let planes = planes_through(&g, columns.each_ref().map(|c| &c[..]), weights).expect("an SSE2 version");
            for (i, plane) in planes.iter().enumerate() {
                let one = g.plane_through([0, 1, 2].map(|k| columns[k][i] * weights[k]));
                assert_eq!(bits(plane), bits(&one), "lane {i} of {g:?}");
            }
        }
    }

    #[test]
    fn two_planes_at_once_equal_two_planes_one_at_a_time() {
        let mut state = 0x7f4a_7c15u32;
        for _ in 0..20_000 {
            let mut next = || value(&mut state) * 2f32.powi((state % 24) as i32 - 12);
            let g = PlaneGeometry { bot_dx: next(), bot_dy: next(), maj_dx: next(), maj_dy: next(), one_over_area: next(), x0: next(), y0: next() };
            let values: [[f32; 2]; 3] = std::array::from_fn(|_| [next(), next()]);
            let planes = two_planes_through(&g, values);
            for (i, plane) in planes.iter().enumerate() {
                let one = g.plane_through([0, 1, 2].map(|k| values[k][i]));
                assert_eq!(bits(plane), bits(&one), "plane {i} of {g:?}");
            }
        }
    }

    /// `largest_lane` bounds the block writes of queued shading (which then store unchecked):
    /// its AVX2 version must give the scalar maximum, high bit set or not, wherever it lies.
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn the_largest_lane_in_avx2_is_the_scalar_maximum() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return eprintln!("no AVX2 on this CPU: the 8-lane path is never taken here");
        }
        let mut state = 0x2545_f491u32;
        for round in 0..20_000 {
            let mut v = [0u32; 8];
            for x in &mut v {
                state ^= state << 13;
                state ^= state >> 17;
                state ^= state << 5;
                // Small indices, and now and then ones past 2^31 (compared unsigned).
                *x = if state % 7 == 0 { state } else { state >> 12 };
            }
            // A large value in every lane in turn: at, just past and just below 2^31, and the top.
            v[round % 8] = v[round % 8].max([u32::MAX, 0x8000_0000, 0x7FFF_FFFF][round % 3]);
            let expected = v.iter().copied().max().unwrap_or(0);
            // SAFETY: the CPU has AVX2.
            assert_eq!(unsafe { avx2::largest(cast(v)) }, expected, "{v:?}");
            let small = v.map(|x| x >> 8);
            assert_eq!(unsafe { avx2::largest(cast(small)) }, small.iter().copied().max().unwrap_or(0), "{small:?}");
        }
    }
}
