//! A batch's outcodes and window coordinates, four vertices at a time.
//!
//! Every vertex of a batch gets its outcode (which view-volume and user planes it is outside)
//! and, when it is inside, its window coordinates, before any primitive is assembled. Done
//! vertex by vertex, each vertex broadcasts its coordinates into registers and packs its
//! outcode bits one plane pair at a time; here four vertices' coordinates are transposed into
//! the lanes of SSE2 vectors (x of all four, y of all four...), and every plane test, the
//! perspective division and the viewport transform are one vector operation for all four.
//! Each lane does the IEEE operations of [`outcode`] and [`ViewportTransform::to_window_into`],
//! in the same order, so the codes and the bits are those of one vertex at a time.

use super::clip::{outcode_with, ClipCode, VIEW_PLANES};
use super::draw::ViewportTransform;
use super::user_clip::UserPlanes;
use super::ClipVertex;
use crate::raster::RasterVertex;

/// Fills `codes` and `window` (resized to `verts.len()`) with the outcode of every vertex and
/// the window coordinates of those inside, with their first `carried` attributes (see
/// [`ViewportTransform::to_window_into`]). The window coordinates of a vertex outside are left unspecified: nothing
/// reads them.
#[inline(always)]
pub fn outcodes_and_window(verts: &[ClipVertex], user: &UserPlanes, viewport: &ViewportTransform, carried: usize, codes: &mut Vec<ClipCode>, window: &mut Vec<RasterVertex>) {
    codes.clear();
    codes.resize(verts.len(), 0);
    window.resize(verts.len(), RasterVertex::default());
    let done = four_at_a_time(verts, user, viewport, carried, codes, window);
    for ((code, w), v) in codes[done..].iter_mut().zip(&mut window[done..]).zip(&verts[done..]) {
        *code = outcode_with(v.clip, user);
        if *code == 0 {
            viewport.to_window_into(v, w, carried);
        }
    }
}

/// The leading groups of four vertices of [`outcodes_and_window`]; returns how many vertices
/// they hold (the rest are done one by one).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn four_at_a_time(verts: &[ClipVertex], user: &UserPlanes, viewport: &ViewportTransform, carried: usize, codes: &mut [ClipCode], window: &mut [RasterVertex]) -> usize {
    let groups = verts.chunks_exact(4).zip(codes.chunks_exact_mut(4)).zip(window.chunks_exact_mut(4));
    for ((group, codes), window) in groups {
        // SAFETY: SSE2 is part of x86_64; each chunk has four elements.
        unsafe { sse2::four(group, viewport, carried, codes, window) };
    }
    let done = verts.len() / 4 * 4;
    if user.any_enabled() {
        for (code, v) in codes[..done].iter_mut().zip(verts) {
            *code |= user.outcode(v.clip);
        }
    }
    done
}

/// Without SSE2 every vertex is done one by one.
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn four_at_a_time(_: &[ClipVertex], _: &UserPlanes, _: &ViewportTransform, _: usize, _: &mut [ClipCode], _: &mut [RasterVertex]) -> usize {
    0
}

#[cfg(target_arch = "x86_64")]
mod sse2 {
    use super::{ClipCode, ClipVertex, RasterVertex, ViewportTransform, VIEW_PLANES};
    use crate::raster::copy_varyings;
    use std::arch::x86_64::*;

    /// `a`, `b`, `c`, `d` as the columns of a matrix, returned as its rows.
    #[inline(always)]
    unsafe fn transpose(a: __m128, b: __m128, c: __m128, d: __m128) -> [__m128; 4] {
        let (ab_lo, ab_hi) = (_mm_unpacklo_ps(a, b), _mm_unpackhi_ps(a, b));
        let (cd_lo, cd_hi) = (_mm_unpacklo_ps(c, d), _mm_unpackhi_ps(c, d));
        [_mm_movelh_ps(ab_lo, cd_lo), _mm_movehl_ps(cd_lo, ab_lo), _mm_movelh_ps(ab_hi, cd_hi), _mm_movehl_ps(cd_hi, ab_hi)]
    }

    /// The view-volume outcodes, window coordinates and attributes of four vertices.
    ///
    /// # Safety
    /// Needs SSE2; every slice holds four elements.
    #[inline(always)]
    pub(super) unsafe fn four(verts: &[ClipVertex], viewport: &ViewportTransform, carried: usize, codes: &mut [ClipCode], window: &mut [RasterVertex]) {
        let clip = |k: usize| -> __m128 { verts[k].clip.into() };
        let [x, y, z, w] = transpose(clip(0), clip(1), clip(2), clip(3));
        // `outcode`: bit i where !(p . clip >= 0), p . clip summed as (x px + z pz) + (y py + w pw).
        let mut outside = _mm_setzero_si128();
        for (i, p) in VIEW_PLANES.iter().enumerate() {
            let term = |v: __m128, factor: f32| _mm_mul_ps(v, _mm_set1_ps(factor));
            let d = _mm_add_ps(_mm_add_ps(term(x, p.x), term(z, p.z)), _mm_add_ps(term(y, p.y), term(w, p.w)));
            let inside = _mm_castps_si128(_mm_cmpge_ps(d, _mm_setzero_ps()));
            outside = _mm_or_si128(outside, _mm_andnot_si128(inside, _mm_set1_epi32(1 << i)));
        }
        // Four codes below 64, packed to 16 bits each.
        let packed: [ClipCode; 8] = std::mem::transmute(_mm_packs_epi32(outside, outside));
        codes.copy_from_slice(&packed[..4]);
        // `to_window_into`: (clip * (1 / w)) * scale + translate.
        let inv_w = _mm_div_ps(_mm_set1_ps(1.0), w);
        let (s, t) = (viewport.scale, viewport.translate);
        let place = |v: __m128, scale: f32, translate: f32| _mm_add_ps(_mm_mul_ps(_mm_mul_ps(v, inv_w), _mm_set1_ps(scale)), _mm_set1_ps(translate));
        let positions = transpose(place(x, s.x, t.x), place(y, s.y, t.y), place(z, s.z, t.z), inv_w);
        for ((out, v), position) in window.iter_mut().zip(verts).zip(positions) {
            // x, y, z and inv_w are adjacent (`RasterVertex` is `repr(C)`).
            _mm_storeu_ps(&mut out.x, position);
            copy_varyings(&mut out.varyings, &v.attrs, carried);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vertex::clip::outcode;
    use glam::Vec4;

    /// Four at a time against one by one, bit for bit, on batches of every length up to 13
    /// (so that every remainder is met) of vertices inside, outside, on the planes and not
    /// finite, with and without user planes.
    #[test]
    fn four_at_a_time_equals_one_by_one() {
        let special = [0.0, -0.0, 1.0, -1.0, 0.5, -2.0, 3.0, 1e30, -1e30, 1e-30, -1e-45, f32::MAX, f32::INFINITY, f32::NEG_INFINITY, f32::NAN];
        let mut seed = 0x2545_F491_4F6C_DD1Du64;
        let mut pick = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            match seed % 8 {
                0 => f32::from_bits((seed >> 32) as u32),
                1..=3 => special[(seed >> 40) as usize % special.len()],
                _ => ((seed >> 40) as f32 / (1u64 << 24) as f32) * 4.0 - 2.0,
            }
        };
        let viewport = ViewportTransform::new(3, -2, 640, 480, 0.1, 0.9);
        let planes = [Vec4::new(1.0, 0.5, 0.0, 0.2), Vec4::new(0.0, -1.0, 0.3, 1.0), Vec4::ZERO, Vec4::ZERO, Vec4::ZERO, Vec4::ZERO];
        let (mut inside, mut outside) = (0, 0);
        for round in 0..4_000 {
            let user = if round % 2 == 0 { UserPlanes::default() } else { UserPlanes::new(planes, 0b11) };
            let carried = [4, 8, 10, 17, 33, crate::raster::MAX_VARYINGS][round % 6];
            let verts: Vec<ClipVertex> = (0..round % 14)
                .map(|_| {
                    let w = if pick() > 0.0 { 1.0 + pick().abs() } else { pick() };
                    let mut v = ClipVertex { clip: Vec4::new(pick(), pick(), pick(), w), ..Default::default() };
                    v.attrs.iter_mut().for_each(|a| *a = pick());
                    v
                })
                .collect();
            let (mut codes, mut window) = (Vec::new(), Vec::new());
            outcodes_and_window(&verts, &user, &viewport, carried, &mut codes, &mut window);
            assert_eq!(codes.len(), verts.len());
            for ((v, &code), w) in verts.iter().zip(&codes).zip(&window) {
                assert_eq!(code, outcode(v.clip) as ClipCode | user.outcode(v.clip), "{:?}", v.clip);
                if code != 0 {
                    outside += 1;
                    continue;
                }
                inside += 1;
                let mut expected = RasterVertex::default();
                viewport.to_window_into(v, &mut expected, carried);
                let bits = |r: &RasterVertex| {
                    let mut b = vec![r.x.to_bits(), r.y.to_bits(), r.z.to_bits(), r.inv_w.to_bits()];
                    b.extend(r.varyings[..carried].iter().map(|a| a.to_bits()));
                    b
                };
                assert_eq!(bits(w), bits(&expected), "{:?}", v.clip);
            }
        }
        assert!(inside > 2_000 && outside > 2_000, "{inside} inside, {outside} outside");
    }
}
