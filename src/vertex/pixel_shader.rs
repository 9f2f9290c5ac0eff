//! The fragment shader of per-pixel lighting (GL_PHONG_WIN): the lighting plan evaluated at every
//! fragment from its interpolated eye position, eye normal and vertex colour.
//!
//! The rasterizer hands it L fragments at once. For plans without colour material the equation
//! is evaluated for all L lanes together (`lighting_lanes.rs`), with exactly the bits
//! [`LightingPlan::shade_pixel`] gives each fragment; a block of 8 under GL's default lighting
//! model (directional lights, an infinite viewer) on the front face goes through the same
//! operations written out in AVX2 (`lighting_directional.rs`). Colour material (whose material
//! colours vary per fragment) takes the scalar path per lane.

use super::lanes::unit_or_zero_lanes;
use super::directional::DirectionalFront;
use super::{LightingPlan, BACK, FRONT};
use crate::raster::{clamp01, FragmentShader, Fragments, Lanes, MAX_VARYINGS};
use crate::vertex::layout::pixel_lighting::{EYE_NORMAL, EYE_POSITION, VERTEX_COLOR};
use std::sync::Arc;

/// Per-pixel lighting of the front or the back faces of primitives (which only two-sided
/// lighting tells apart).
pub struct PixelLightingShader {
    pub plan: Arc<LightingPlan>,
    pub back_facing: bool,
    /// The plan's lanes read the normal alone ([`READS_NORMAL`]).
    normal_only: bool,
    /// The plan reduced for the AVX2 block shader, where it reduces and this shader lights
    /// the front face.
    directional: Option<DirectionalFront>,
}

/// What the lanes of a plan with directional lights and an infinite viewer (GL's defaults)
/// read: the normal alone. Any other plan reads more (a local viewer or a positional light the
/// eye position, colour material, lit by the scalar path, the vertex colour too), and gets all
/// of them: each smaller set is another copy of the interpolation in every span loop.
const READS_NORMAL: u64 = 0b111 << EYE_NORMAL;

impl PixelLightingShader {
    pub fn new(plan: Arc<LightingPlan>, back_facing: bool) -> Self {
        let normal_only = plan.lights_in_lanes() && !plan.reads_eye_position();
        let front = !(back_facing && plan.two_sided());
        let directional = if front { plan.directional_front() } else { None };
        PixelLightingShader { plan, back_facing, normal_only, directional }
    }
}

impl FragmentShader for PixelLightingShader {
    /// Eye position, eye normal and vertex colour (the fog coordinate after them is read by the
    /// rasterizer's fog stage, not here).
    const READS: usize = VERTEX_COLOR + 4;
    /// Interpolating the rest would cost a bench-like plan seven of its ten varyings' planes
    /// and divisions per fragment.
    const FEWER_READS: u64 = READS_NORMAL;
    /// Most lanes of a small triangle's groups are outside it or hidden: lighting only full
    /// groups of the fragments that pass the depth test costs less than half as many groups.
    const QUEUED: bool = true;

    #[inline(always)]
    fn reads_fewer(&self) -> bool {
        self.normal_only
    }

    #[inline(always)]
    fn shade<const L: usize>(&self, v: &[Lanes<L>; MAX_VARYINGS], fragments: &Fragments<L>, rgba: &mut [Lanes<L>; 4]) {
        #[cfg(target_arch = "x86_64")]
        if let (8, Some(directional), true) = (L, &self.directional, crate::raster::has_avx2()) {
            // SAFETY: L is 8, so these are the same types; the CPU runs AVX2.
            unsafe {
                let normal = &*(v[EYE_NORMAL..EYE_NORMAL + 3].as_ptr() as *const [Lanes<8>; 3]);
                return directional.shade_avx2(normal, &mut *(rgba as *mut [Lanes<L>; 4] as *mut [Lanes<8>; 4]));
            }
        }
        if self.plan.lights_in_lanes() {
            self.plan.shade_pixel_lanes(v, self.back_facing, rgba)
        } else {
            self.shade_each_lane(v, fragments, rgba)
        }
    }
}

impl PixelLightingShader {
    /// One fragment.
    #[inline]
    fn shade_one(&self, v: &[f32; MAX_VARYINGS]) -> [f32; 4] {
        self.plan.shade_pixel(v, self.back_facing)
    }

    /// The scalar path, one lane at a time.
    fn shade_each_lane<const L: usize>(&self, v: &[Lanes<L>; MAX_VARYINGS], fragments: &Fragments<L>, rgba: &mut [Lanes<L>; 4]) {
        for k in 0..L {
            let c = self.shade_one(&fragments.fragment(v, k));
            for (channel, value) in rgba.iter_mut().zip(c) {
                channel[k] = value;
            }
        }
    }
}

impl LightingPlan {
    /// [`Self::shade_pixel`] for L fragments at once (`v[i][k]` is varying `i` of fragment `k`),
    /// for plans without colour material.
    #[inline(always)]
    fn shade_pixel_lanes<const L: usize>(&self, v: &[Lanes<L>; MAX_VARYINGS], back_facing: bool, rgba: &mut [Lanes<L>; 4]) {
        // Only the face shade_pixel returns is evaluated; the other face's terms never mix in.
        let face = if back_facing && self.two_sided() { BACK } else { FRONT };
        let eye = [v[EYE_POSITION], v[EYE_POSITION + 1], v[EYE_POSITION + 2]];
        let normal = unit_or_zero_lanes(&[v[EYE_NORMAL], v[EYE_NORMAL + 1], v[EYE_NORMAL + 2]]);
        let [sums] = self.sum_lanes(&eye, &normal, [face]);
        for c in 0..3 {
            // The secondary colour adds to RGB only. A plain loop: through from_fn the lanes
            // were clamped one at a time and gathered back. Without a separate specular colour
            // the secondary sum is zero, and a clamped primary (+0 to 1, never -0) plus +0 is
            // itself: the addition is left out.
            for k in 0..L {
                let primary = clamp01(sums.primary[c][k]);
                rgba[c][k] = if self.separate_specular() { primary + clamp01(sums.secondary[c][k]) } else { primary };
            }
        }
        rgba[3] = [clamp01(self.faces[face].material.diffuse.w); L];
    }
}

#[cfg(test)]
mod tests {
    use super::super::lanes::fixtures::*;
    use crate::vertex::lighting::{LightEnables, LightingInputs};
    use super::*;
    use std::array::from_fn;

    fn random_varyings<const L: usize>(r: &mut Random) -> [Lanes<L>; MAX_VARYINGS] {
        let mut v = [[0.0; L]; MAX_VARYINGS];
        for k in 0..L {
            v[EYE_POSITION][k] = r.range(-4.0, 4.0);
            v[EYE_POSITION + 1][k] = r.range(-4.0, 4.0);
            v[EYE_POSITION + 2][k] = r.range(-8.0, 1.0);
            for axis in 0..3 {
                v[EYE_NORMAL + axis][k] = r.normal_component();
            }
            for c in 0..4 {
                v[VERTEX_COLOR + c][k] = r.range(0.0, 1.0);
            }
        }
        v
    }

    fn check_lanes<const L: usize>(shader: &PixelLightingShader, r: &mut Random, name: &str) {
        let read = if shader.reads_fewer() { PixelLightingShader::FEWER_READS } else { !0 };
        for _ in 0..2000 {
            let v = random_varyings::<L>(r);
            // The span loop interpolates only what the shader says it reads, leaving the
            // rest zero: that must not change a bit either.
            let only_read: [Lanes<L>; MAX_VARYINGS] = from_fn(|i| if read & (1 << i) != 0 { v[i] } else { [0.0; L] });
            for inputs in [&v, &only_read] {
                let mut lanes = [[0.0; L]; 4];
                shader.shade::<L>(inputs, &Fragments::anywhere(PixelLightingShader::READS), &mut lanes);
                for k in 0..L {
                    let one: [f32; MAX_VARYINGS] = from_fn(|i| v[i][k]);
                    let scalar = shader.shade_one(&one);
                    let got: [f32; 4] = from_fn(|c| lanes[c][k]);
                    assert_eq!(got.map(f32::to_bits), scalar.map(f32::to_bits), "{name}, L = {L}, reads {read:#b}, inputs {one:?}: {got:?} != {scalar:?}");
                }
            }
        }
    }

    #[test]
    fn lanes_equal_the_scalar_shader_bit_for_bit() {
        let mut r = Random(0x9E37_79B9_7F4A_7C15);
        let plans = [
            ("bench-like", bench_like()),
            ("directional lights", directional_lights(&mut r)),
            ("several lights", several_lights(&mut r)),
            ("two-sided", two_sided(&mut r)),
            ("colour material", colour_material()),
            ("matte, local viewer", matte_local_viewer()),
        ];
        let mut fewer = Vec::new();
        for (name, (state, enables)) in plans {
            let plan = Arc::new(LightingPlan::new(&state, &enables));
            for back_facing in [false, true] {
                let shader = PixelLightingShader::new(plan.clone(), back_facing);
                fewer.push(shader.reads_fewer());
                check_lanes::<4>(&shader, &mut r, name);
                check_lanes::<8>(&shader, &mut r, name);
            }
        }
        assert!(fewer.contains(&true) && fewer.contains(&false), "both sets of varyings are tested");
    }

    #[test]
    fn directional_lights_seen_from_afar_take_the_block_shader() {
        let mut r = Random(0x3C6E_F372_FE94_F82B);
        let takes = |(state, enables): (LightingInputs, LightEnables), back_facing: bool| {
            PixelLightingShader::new(Arc::new(LightingPlan::new(&state, &enables)), back_facing).directional.is_some()
        };
        assert!(takes(bench_like(), false) && takes(bench_like(), true), "one-sided: both facings light the front");
        assert!(takes(directional_lights(&mut r), false));
        // Two-sided: the front only (shininess 0 there, an integer).
        assert!(takes(two_sided(&mut r), false) && !takes(two_sided(&mut r), true));
        assert!(!takes(several_lights(&mut r), false), "positional lights");
        assert!(!takes(matte_local_viewer(), false), "a local viewer");
        assert!(!takes(colour_material(), false), "colour material");
        let (mut state, enables) = bench_like();
        state.materials[FRONT].shininess = 12.5;
        assert!(!takes((state, enables), false), "a fractional shininess");
    }

    #[test]
    fn the_bench_plan_takes_the_vector_path() {
        let (state, enables) = bench_like();
        let plan = LightingPlan::new(&state, &enables);
        assert!(!plan.color_material && plan.needs_half && !plan.local_viewer);
        assert!(plan.lights.len() == 1 && plan.lights[0].specular);
        // A directional light and an infinite viewer: the normal is all the lanes read.
        assert!(PixelLightingShader::new(Arc::new(plan), false).reads_fewer());
        assert_eq!(PixelLightingShader::FEWER_READS, 0b111 << EYE_NORMAL);
    }
}
