//! Per-pixel lighting of GL's default lighting model (every light directional, the viewer
//! infinite) on the front face, written out in AVX2 for a block of 8 fragments.
//!
//! The lanes code (`lighting_lanes.rs`) expresses the equation for any plan as loops over
//! lanes that the compiler turns into vector code; for a block of queued fragments that walks
//! the plan's general case (positional lights, attenuation, faces) for every block and spills
//! half of the vector registers (docs/performance.md compares the two). Here the plan is reduced
//! once per state to splatted constants, and the same f32 (and, for the power, f64) operations
//! are issued in the same order, so every lane has the bits the lanes code gives it (a test
//! compares them).

use super::{pow_unsettled_lanes, Geometry, LightingPlan, FRONT, POW_MARGIN};
use crate::raster::{clamp01, Lanes};

/// 8 copies of a value, for a vector operand read from memory.
type Splat = [f32; 8];

/// One directional light's constants, splatted.
#[derive(Clone, Debug, PartialEq)]
struct SplatLight {
    to_light: [Splat; 3],
    /// The infinite viewer's half vector, where the specular term needs it.
    half: Option<[Splat; 3]>,
    ambient: [Splat; 3],
    diffuse: [Splat; 3],
    /// The specular product, where the specular term can be non-zero.
    specular: Option<[Splat; 3]>,
}

/// A plan reduced to what per-pixel lighting of its front face reads, when every light is
/// directional, the viewer is infinite, no colour material tracks a material colour and the
/// shininess is an integer power (every shininess lecture code sets): see
/// [`LightingPlan::directional_front`].
#[derive(Clone, Debug, PartialEq)]
pub(super) struct DirectionalFront {
    scene: [Splat; 3],
    alpha: Splat,
    /// The shininess, an integer in 0..=128.
    power: u32,
    separate_specular: bool,
    lights: Vec<SplatLight>,
}

impl LightingPlan {
    /// The plan as a [`DirectionalFront`], where it reduces to one.
    pub(super) fn directional_front(&self) -> Option<DirectionalFront> {
        let face = &self.faces[FRONT];
        let shininess = face.material.shininess;
        let power = shininess as u32;
        if !self.lights_in_lanes() || self.local_viewer || power as f32 != shininess || power > 128 {
            return None;
        }
        let splat3 = |v: glam::Vec4| [[v.x; 8], [v.y; 8], [v.z; 8]];
        let light = |planned: &super::PlannedLight| {
            // A spot factor (rare on a directional light) leaves the general per-pixel path.
            let Geometry::Directional { to_light, infinite_half, spot: None } = planned.geometry else { return None };
            let products = &planned.products[FRONT];
            Some(SplatLight {
                to_light: splat3(to_light.extend(0.0)),
                half: (self.needs_half && planned.specular).then(|| splat3(infinite_half.extend(0.0))),
                ambient: splat3(products.ambient),
                diffuse: splat3(products.diffuse),
                specular: planned.specular.then(|| splat3(products.specular)),
            })
        };
        Some(DirectionalFront {
            scene: splat3(face.scene),
            alpha: [clamp01(face.material.diffuse.w); 8],
            power,
            separate_specular: self.separate_specular,
            lights: self.lights.iter().map(light).collect::<Option<_>>()?,
        })
    }
}

impl DirectionalFront {
    /// The colours of 8 fragments with eye normals `normal` (`normal[axis][lane]`, not yet of
    /// unit length), as `shade_pixel_lanes` gives them.
    ///
    /// # Safety
    /// The CPU runs AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(super) unsafe fn shade_avx2(&self, normal: &[Lanes<8>; 3], rgba: &mut [Lanes<8>; 4]) {
        use std::arch::x86_64::*;
        let load = |v: &Splat| _mm256_loadu_ps(v.as_ptr());
        let zero = _mm256_setzero_ps();
        let one = _mm256_set1_ps(1.0);
        // unit_or_zero_lanes: v * (1 / sqrt(v.v)) where v.v > 0, else v.
        let v = normal.map(|axis| _mm256_loadu_ps(axis.as_ptr()));
        let len2 = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(v[0], v[0]), _mm256_mul_ps(v[1], v[1])), _mm256_mul_ps(v[2], v[2]));
        let inv_len = _mm256_div_ps(one, _mm256_sqrt_ps(len2));
        let positive = _mm256_cmp_ps::<_CMP_GT_OQ>(len2, zero);
        let n = v.map(|axis| _mm256_blendv_ps(axis, _mm256_mul_ps(axis, inv_len), positive));
        // dot3_with: summed left to right.
        let dot = |d: &[Splat; 3]| _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(n[0], load(&d[0])), _mm256_mul_ps(n[1], load(&d[1]))), _mm256_mul_ps(n[2], load(&d[2])));
        // add_scaled: colour * weight + sum.
        let add_scaled = |sum: &mut [__m256; 3], colour: &[Splat; 3], weight: __m256| {
            for c in 0..3 {
                sum[c] = _mm256_add_ps(_mm256_mul_ps(load(&colour[c]), weight), sum[c]);
            }
        };
        let mut primary = self.scene.each_ref().map(load);
        let mut secondary = [zero; 3];
        let max_finite = _mm256_set1_ps(f32::MAX);
        for light in &self.lights {
            // lit_lanes: the diffuse factor max(n.L, 0) (a NaN becomes 0), the specular one
            // max(n.H, 0)^shininess where n.L > 0.
            let n_dot_l = dot(&light.to_light);
            let diffuse = _mm256_min_ps(_mm256_max_ps(n_dot_l, zero), max_finite);
            let lit = _mm256_cmp_ps::<_CMP_GT_OQ>(n_dot_l, zero);
            let side_factor = match &light.half {
                None => one,
                // A block wholly on the unlit side skips the power.
                Some(_) if _mm256_movemask_ps(lit) == 0 => zero,
                Some(half) => _mm256_min_ps(self.power_avx2(_mm256_max_ps(dot(half), zero)), max_finite),
            };
            let specular = _mm256_and_ps(lit, side_factor);
            add_scaled(&mut primary, &light.ambient, one);
            add_scaled(&mut primary, &light.diffuse, diffuse);
            // Not through a pointer chosen at run time, so that the sums stay in registers.
            match (&light.specular, self.separate_specular) {
                (Some(product), true) => add_scaled(&mut secondary, product, specular),
                (Some(product), false) => add_scaled(&mut primary, product, specular),
                (None, _) => {}
            }
        }
        // clamp01: (c > 0 ? c : 0), then (c < 1 ? c : 1); max and min take their second
        // operand on NaN and on equal zeros, which is what those selects give.
        let clamp = |c: __m256| _mm256_min_ps(_mm256_max_ps(c, zero), one);
        for c in 0..3 {
            let colour = if self.separate_specular { _mm256_add_ps(clamp(primary[c]), clamp(secondary[c])) } else { clamp(primary[c]) };
            _mm256_storeu_ps(rgba[c].as_mut_ptr(), colour);
        }
        rgba[3] = self.alpha;
    }

    /// pow_lanes for the integer shininess: repeated squaring in f64, each lane rounded once
    /// to f32 where the margin shows that rounding is libm's; the rest through libm.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline]
    unsafe fn power_avx2(&self, x: std::arch::x86_64::__m256) -> std::arch::x86_64::__m256 {
        use std::arch::x86_64::*;
        let mut base = [_mm256_cvtps_pd(_mm256_castps256_ps128(x)), _mm256_cvtps_pd(_mm256_extractf128_ps::<1>(x))];
        let mut power = [_mm256_set1_pd(1.0); 2];
        let mut bits = self.power;
        while bits != 0 {
            if bits & 1 != 0 {
                power = [_mm256_mul_pd(power[0], base[0]), _mm256_mul_pd(power[1], base[1])];
            }
            bits >>= 1;
            if bits != 0 {
                base = [_mm256_mul_pd(base[0], base[0]), _mm256_mul_pd(base[1], base[1])];
            }
        }
        let rounded = |factor: f64| {
            let factor = _mm256_set1_pd(factor);
            let halves = power.map(|p| _mm256_cvtpd_ps(_mm256_mul_pd(p, factor)));
            _mm256_set_m128(halves[1], halves[0])
        };
        let (low, high) = (rounded(1.0 - POW_MARGIN), rounded(1.0 + POW_MARGIN));
        let settled = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_EQ_OQ>(low, high));
        if settled == 0xff {
            return low;
        }
        self.unsettled_powers(x, low, settled)
    }

    /// The lanes of [`Self::power_avx2`] too near an f32 rounding boundary, through libm (as
    /// pow_lanes takes them).
    #[cfg(target_arch = "x86_64")]
    #[cold]
    #[inline(never)]
    fn unsettled_powers(&self, x: std::arch::x86_64::__m256, low: std::arch::x86_64::__m256, settled: i32) -> std::arch::x86_64::__m256 {
        // SAFETY: plain reinterpretations of 8 f32 lanes.
        let (x, mut result): (Lanes<8>, Lanes<8>) = unsafe { (std::mem::transmute(x), std::mem::transmute(low)) };
        let settled: [bool; 8] = std::array::from_fn(|k| settled & (1 << k) != 0);
        pow_unsettled_lanes(&x, self.power as f32, &settled, &mut result);
        // SAFETY: as above.
        unsafe { std::mem::transmute(result) }
    }
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;

    /// Whether the repeated squaring of `x` rounds to one f32 across the margin (the lane
    /// then takes the fast value, else libm's), computed apart from the code under test.
    fn settles(x: f32, power: u32) -> bool {
        let (mut base, mut product, mut bits) = (x as f64, 1.0f64, power);
        while bits != 0 {
            if bits & 1 != 0 {
                product *= base;
            }
            bits >>= 1;
            if bits != 0 {
                base *= base;
            }
        }
        (product * (1.0 - POW_MARGIN)) as f32 == (product * (1.0 + POW_MARGIN)) as f32
    }

    /// The block shader's power, against libm for every integer shininess on values where a
    /// highlight's power is far from 0 (near 1, where the fast product most often lies too near
    /// an f32 rounding boundary and the lane goes through libm), and at the edges.
    #[test]
    fn the_block_power_equals_libm_bit_for_bit() {
        if !crate::raster::has_avx2() {
            return;
        }
        let mut r = super::super::fixtures::Random(0x2545_F491_4F6C_DD1D);
        let edges = [0.0, -0.0, 1.0, 1.0 - f32::EPSILON / 2.0, 1.0 + f32::EPSILON, f32::MIN_POSITIVE, 1e-45, 0.5];
        let mut through_libm = 0;
        for power in 0..=128 {
            let face = DirectionalFront { scene: [[0.0; 8]; 3], alpha: [1.0; 8], power, separate_specular: false, lights: Vec::new() };
            for round in 0..400 {
                let x: Lanes<8> = if round == 0 { edges } else { std::array::from_fn(|_| r.range(if round % 2 == 0 { 0.0 } else { 0.95 }, 1.0001)) };
                // SAFETY (both): the CPU runs AVX2; plain reinterpretations of 8 f32 lanes.
                let fast: Lanes<8> = unsafe { std::mem::transmute(face.power_avx2(std::mem::transmute(x))) };
                for k in 0..8 {
                    let exact = super::super::libm_pow(x[k], power as f32);
                    assert_eq!(fast[k].to_bits(), exact.to_bits(), "{}^{power}", x[k]);
                    through_libm += !settles(x[k], power) as u32;
                }
            }
        }
        assert!(through_libm > 0, "some lanes lie near an f32 rounding boundary and take libm's value");
    }
}
