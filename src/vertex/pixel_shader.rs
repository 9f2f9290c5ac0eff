//! The fragment shader of per-pixel lighting (GL_PHONG_WIN): the lighting plan evaluated at every
//! fragment from its interpolated eye position, eye normal and vertex colour.
//!
//! The rasterizer hands it L fragments at once. For plans without colour material the equation
//! is evaluated here for all L lanes together, struct-of-arrays, so that the compiler turns the
//! lane loops into SIMD: the same f32 operations in the same order as
//! [`LightingPlan::shade_pixel`], so every lane's colour has exactly the bits the scalar path
//! gives (every branch on the plan is taken once per group, outside the lane loops, and what
//! differs per lane is a select). The one expensive call, x^shininess, goes through
//! [`super::pow_lanes`], as the scalar path's does.
//! Colour material (whose material colours vary per fragment) takes the scalar path per lane.

use super::{dot3, pow_lanes, Geometry, LightingPlan, PlannedLight, BACK, FRONT};
use crate::raster::{FragmentShader, Lanes, MAX_VARYINGS};
use crate::vertex::layout::{EYE_NORMAL, EYE_POSITION, VERTEX_COLOR};
use glam::Vec3;
use std::array::from_fn;
use std::sync::Arc;

/// Per-pixel lighting of the front or the back faces of primitives (which only two-sided
/// lighting tells apart).
pub struct PixelLightingShader {
    pub plan: Arc<LightingPlan>,
    pub back_facing: bool,
}

impl FragmentShader for PixelLightingShader {
    /// Eye position, eye normal and vertex colour (the fog coordinate after them is read by the
    /// rasterizer's fog stage, not here).
    const READS: usize = VERTEX_COLOR + 4;

    #[inline]
    fn shade(&self, v: &[f32; MAX_VARYINGS]) -> [f32; 4] {
        self.plan.shade_pixel(v, self.back_facing)
    }

    #[inline(always)]
    fn shade_lanes<const L: usize>(&self, v: &[Lanes<L>; MAX_VARYINGS], count: usize, rgba: &mut [Lanes<L>; 4]) {
        if self.plan.color_material {
            self.shade_each_lane(v, count, rgba)
        } else {
            self.plan.shade_pixel_lanes(v, self.back_facing, rgba)
        }
    }
}

impl PixelLightingShader {
    /// The scalar path, one lane at a time.
    fn shade_each_lane<const L: usize>(&self, v: &[Lanes<L>; MAX_VARYINGS], count: usize, rgba: &mut [Lanes<L>; 4]) {
        for k in 0..L {
            let mut one = [0.0; MAX_VARYINGS];
            for (value, lanes) in one.iter_mut().zip(v).take(count) {
                *value = lanes[k];
            }
            let c = self.shade(&one);
            for (channel, value) in rgba.iter_mut().zip(c) {
                channel[k] = value;
            }
        }
    }
}

/// A 3-vector per lane: `v[axis][lane]`.
type Vec3Lanes<const L: usize> = [Lanes<L>; 3];

/// [`super::LightRay`] for L fragments.
struct RayLanes<const L: usize> {
    to_light: Vec3Lanes<L>,
    half: Option<Vec3Lanes<L>>,
    attenuation: Option<Lanes<L>>,
}

impl LightingPlan {
    /// [`Self::shade_pixel`] for L fragments at once (`v[i][k]` is varying `i` of fragment `k`),
    /// for plans without colour material.
    #[inline(always)]
    fn shade_pixel_lanes<const L: usize>(&self, v: &[Lanes<L>; MAX_VARYINGS], back_facing: bool, rgba: &mut [Lanes<L>; 4]) {
        debug_assert!(!self.color_material);
        // Only the face shade_pixel returns is evaluated; the other face's terms never mix in.
        let face = if back_facing && self.two_sided() { BACK } else { FRONT };
        // The back face is lit with the negated normal.
        let sign = if face == FRONT { 1.0 } else { -1.0 };
        let eye = [v[EYE_POSITION], v[EYE_POSITION + 1], v[EYE_POSITION + 2]];
        let normal = unit_or_zero_lanes(&[v[EYE_NORMAL], v[EYE_NORMAL + 1], v[EYE_NORMAL + 2]]);
        let eye_dir = if self.local_viewer { unit_lanes(&eye) } else { [[0.0; L]; 3] };
        let plan = &self.faces[face];
        let mut primary = splat3(plan.scene.truncate());
        let mut secondary = [[0.0; L]; 3];
        for light in &self.lights {
            let ray = self.ray_lanes(light, &eye, &eye_dir);
            let n_dot_l = dot3_lanes(&normal, &ray.to_light).map(|d| sign * d);
            let n_dot_h = ray.half.map(|h| dot3_lanes(&normal, &h).map(|d| sign * d));
            let (mut diffuse, mut specular) = lit_lanes(&n_dot_l, n_dot_h.as_ref(), plan.material.shininess);
            let products = &light.products[face];
            match ray.attenuation {
                Some(att) => {
                    add_scaled(&mut primary, products.ambient.truncate(), &att);
                    diffuse = from_fn(|k| diffuse[k] * att[k]);
                    specular = from_fn(|k| specular[k] * att[k]);
                }
                // The ambient product times an attenuation of exactly 1.
                None => add_scaled(&mut primary, products.ambient.truncate(), &[1.0; L]),
            }
            add_scaled(&mut primary, products.diffuse.truncate(), &diffuse);
            if light.specular {
                let sum = if self.separate_specular { &mut secondary } else { &mut primary };
                add_scaled(sum, products.specular.truncate(), &specular);
            }
        }
        for c in 0..3 {
            // The secondary colour adds to RGB only.
            rgba[c] = from_fn(|k| clamp_unit(primary[c][k]) + clamp_unit(secondary[c][k]));
        }
        rgba[3] = [clamp_unit(plan.material.diffuse.w); L];
    }

    /// [`Self::ray`] for L fragments at eye positions `eye`.
    #[inline(always)]
    fn ray_lanes<const L: usize>(&self, light: &PlannedLight, eye: &Vec3Lanes<L>, eye_dir: &Vec3Lanes<L>) -> RayLanes<L> {
        let wants_half = self.needs_half && light.specular;
        match light.geometry {
            Geometry::Directional { to_light, infinite_half } => {
                let to_light = splat3(to_light);
                let half = wants_half
                    .then(|| if self.local_viewer { self.half_lanes(&to_light, eye_dir) } else { splat3(infinite_half) });
                RayLanes { to_light, half, attenuation: None }
            }
            Geometry::Positional { position, attenuation, spot } => {
                let position = position.to_array();
                let v: Vec3Lanes<L> = from_fn(|c| from_fn(|k| position[c] - eye[c][k]));
                let inv_dist = dot3_lanes(&v, &v).map(|d| 1.0 / d.sqrt());
                let to_light = from_fn(|c| from_fn(|k| v[c][k] * inv_dist[k]));
                let spot_factor = spot.map(|s| {
                    let from_light = to_light.map(|axis| axis.map(|t| -t));
                    let c = dot3_lanes(&from_light, &splat3(s.direction));
                    let power = pow_lanes(&c, s.exponent);
                    from_fn(|k| if s.cos_cutoff < c[k] { power[k] } else { 0.0 })
                });
                let distance_factor = attenuation.map(|a| {
                    inv_dist.map(|inv_dist| {
                        let d = 1.0 / inv_dist;
                        1.0 / (a.x * (inv_dist * d) + a.y * d + a.z * (d * d))
                    })
                });
                let attenuation = match (distance_factor, spot_factor) {
                    (Some(d), Some(s)) => Some(from_fn(|k| d[k] * s[k])),
                    (d, s) => d.or(s),
                };
                let half = wants_half.then(|| self.half_lanes(&to_light, eye_dir));
                RayLanes { to_light, half, attenuation }
            }
        }
    }

    /// The half vector between the light and the viewer (`half_from` in [`Self::ray`]).
    #[inline(always)]
    fn half_lanes<const L: usize>(&self, to_light: &Vec3Lanes<L>, eye_dir: &Vec3Lanes<L>) -> Vec3Lanes<L> {
        if self.local_viewer {
            unit_lanes(&from_fn(|c| from_fn(|k| to_light[c][k] - eye_dir[c][k])))
        } else {
            // to_light + (0, 0, 1), adding the zeros too (they turn -0 into +0).
            let z = Vec3::Z.to_array();
            unit_lanes(&from_fn(|c| to_light[c].map(|t| t + z[c])))
        }
    }
}

/// [`super::lit`] for L fragments.
#[inline(always)]
fn lit_lanes<const L: usize>(n_dot_l: &Lanes<L>, n_dot_h: Option<&Lanes<L>>, shininess: f32) -> (Lanes<L>, Lanes<L>) {
    let diffuse = n_dot_l.map(|d| d.max(0.0).min(f32::MAX));
    // A group wholly on the unlit side (common: half of every sphere) skips the power.
    let any_lit = n_dot_l.iter().fold(false, |any, &d| any | (d > 0.0));
    let lit_side_factor = match n_dot_h {
        Some(d) if any_lit => pow_lanes(&d.map(|d| d.max(0.0)), shininess).map(|p| p.min(f32::MAX)),
        Some(_) => [0.0; L],
        None => [1.0; L],
    };
    let specular = from_fn(|k| if n_dot_l[k] > 0.0 { lit_side_factor[k] } else { 0.0 });
    (diffuse, specular)
}

#[inline(always)]
fn splat3<const L: usize>(v: Vec3) -> Vec3Lanes<L> {
    [[v.x; L], [v.y; L], [v.z; L]]
}

/// [`dot3`] per lane: summed left to right.
#[inline(always)]
fn dot3_lanes<const L: usize>(a: &Vec3Lanes<L>, b: &Vec3Lanes<L>) -> Lanes<L> {
    from_fn(|k| dot3(Vec3::new(a[0][k], a[1][k], a[2][k]), Vec3::new(b[0][k], b[1][k], b[2][k])))
}

/// [`super::unit`] per lane.
#[inline(always)]
fn unit_lanes<const L: usize>(v: &Vec3Lanes<L>) -> Vec3Lanes<L> {
    let inv_len = dot3_lanes(v, v).map(|d| 1.0 / d.sqrt());
    v.map(|axis| from_fn(|k| axis[k] * inv_len[k]))
}

/// [`super::unit_or_zero`] per lane.
#[inline(always)]
fn unit_or_zero_lanes<const L: usize>(v: &Vec3Lanes<L>) -> Vec3Lanes<L> {
    let len2 = dot3_lanes(v, v);
    let inv_len = len2.map(|d| 1.0 / d.sqrt());
    v.map(|axis| from_fn(|k| if len2[k] > 0.0 { axis[k] * inv_len[k] } else { axis[k] }))
}

/// sum += colour * weight per lane (glam's `Vec4 * f32 + Vec4`, RGB only).
#[inline(always)]
fn add_scaled<const L: usize>(sum: &mut Vec3Lanes<L>, colour: Vec3, weight: &Lanes<L>) {
    let colour = colour.to_array();
    for c in 0..3 {
        sum[c] = from_fn(|k| colour[c] * weight[k] + sum[c][k]);
    }
}

/// One channel of [`super::clamp01`], with SSE's max and min semantics (a NaN becomes 0, -0
/// becomes +0), which glam's Vec4 clamp has.
#[inline(always)]
fn clamp_unit(c: f32) -> f32 {
    let c = if c > 0.0 { c } else { 0.0 };
    if c < 1.0 { c } else { 1.0 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vertex::lighting::{LightEnables, LightingState};
    use glam::Vec4;

    /// xorshift64*: reproducible inputs without a dependency.
    struct Random(u64);

    impl Random {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
        }

        /// Uniform in [lo, hi).
        fn range(&mut self, lo: f32, hi: f32) -> f32 {
            lo + (hi - lo) * ((self.next() >> 40) as f32 / (1u64 << 24) as f32)
        }

        fn one_in(&mut self, n: u64) -> bool {
            self.next() % n == 0
        }

        /// A normal component: mostly ordinary, sometimes exactly zero, huge, tiny or not finite.
        fn normal_component(&mut self) -> f32 {
            match self.next() % 40 {
                0 => 0.0,
                1 => -0.0,
                2 => 1e30,
                3 => 1e-30,
                4 if self.one_in(4) => f32::NAN,
                5 if self.one_in(4) => f32::INFINITY,
                _ => self.range(-1.0, 1.0),
            }
        }
    }

    fn material_colour(r: &mut Random) -> Vec4 {
        Vec4::new(r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0))
    }

    /// One white directional light with a white specular material of shininess 40: the `phong`
    /// bench scene's plan.
    fn bench_like() -> (LightingState, LightEnables) {
        let mut s = LightingState::default();
        s.lights[0].position = Vec4::new(1.0, 1.0, 1.0, 0.0);
        s.materials[FRONT].specular = Vec4::ONE;
        s.materials[FRONT].shininess = 40.0;
        let mut e = LightEnables::default();
        e.lights[0] = true;
        (s, e)
    }

    /// Four lights: directional, positional with attenuation, two spots (an integer and a
    /// fractional exponent, one attenuated); local viewer and separate specular.
    fn several_lights(r: &mut Random) -> (LightingState, LightEnables) {
        let (mut s, mut e) = bench_like();
        s.materials[FRONT] = crate::vertex::lighting::Material {
            ambient: material_colour(r),
            diffuse: material_colour(r),
            specular: material_colour(r),
            emission: material_colour(r) * 0.2,
            shininess: 17.0,
            ..s.materials[FRONT]
        };
        for i in 1..4 {
            e.lights[i] = true;
            let light = &mut s.lights[i];
            light.ambient = material_colour(r) * 0.3;
            light.diffuse = material_colour(r);
            light.specular = material_colour(r);
            light.position = Vec4::new(r.range(-3.0, 3.0), r.range(-3.0, 3.0), r.range(-4.0, 2.0), 1.0);
        }
        s.lights[1].attenuation = Vec3::new(0.5, 0.2, 0.05);
        s.lights[2].spot_cutoff = 60.0;
        s.lights[2].spot_exponent = 6.0;
        s.lights[2].spot_direction = Vec3::new(0.2, -0.3, -1.0);
        s.lights[3].spot_cutoff = 80.0;
        s.lights[3].spot_exponent = 2.5;
        s.lights[3].spot_direction = Vec3::new(-0.1, 0.4, -1.0);
        s.lights[3].attenuation = Vec3::new(1.0, 0.0, 0.1);
        s.model.local_viewer = true;
        s.model.separate_specular = true;
        (s, e)
    }

    /// Two-sided, with a shiny back (fractional shininess) and a dull front (shininess 0).
    fn two_sided(r: &mut Random) -> (LightingState, LightEnables) {
        let (mut s, e) = bench_like();
        s.model.two_side = true;
        s.materials[FRONT].shininess = 0.0;
        s.materials[BACK].diffuse = material_colour(r);
        s.materials[BACK].specular = material_colour(r);
        s.materials[BACK].shininess = 12.5;
        (s, e)
    }

    fn colour_material() -> (LightingState, LightEnables) {
        let (s, mut e) = bench_like();
        e.color_material = true;
        (s, e)
    }

    /// Directional with a local viewer and a black specular material (no specular term).
    fn matte_local_viewer() -> (LightingState, LightEnables) {
        let (mut s, e) = bench_like();
        s.materials[FRONT].specular = Vec4::new(0.0, 0.0, 0.0, 1.0);
        s.model.local_viewer = true;
        (s, e)
    }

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
        for _ in 0..2000 {
            let v = random_varyings::<L>(r);
            let mut lanes = [[0.0; L]; 4];
            shader.shade_lanes::<L>(&v, PixelLightingShader::READS, &mut lanes);
            for k in 0..L {
                let one: [f32; MAX_VARYINGS] = from_fn(|i| v[i][k]);
                let scalar = shader.shade(&one);
                let got: [f32; 4] = from_fn(|c| lanes[c][k]);
                assert_eq!(got.map(f32::to_bits), scalar.map(f32::to_bits), "{name}, L = {L}, inputs {one:?}: {got:?} != {scalar:?}");
            }
        }
    }

    #[test]
    fn lanes_equal_the_scalar_shader_bit_for_bit() {
        let mut r = Random(0x9E37_79B9_7F4A_7C15);
        let plans = [
            ("bench-like", bench_like()),
            ("several lights", several_lights(&mut r)),
            ("two-sided", two_sided(&mut r)),
            ("colour material", colour_material()),
            ("matte, local viewer", matte_local_viewer()),
        ];
        for (name, (state, enables)) in plans {
            let plan = Arc::new(LightingPlan::new(&state, &enables));
            for back_facing in [false, true] {
                let shader = PixelLightingShader { plan: plan.clone(), back_facing };
                check_lanes::<4>(&shader, &mut r, name);
                check_lanes::<8>(&shader, &mut r, name);
            }
        }
    }

    #[test]
    fn the_bench_plan_takes_the_vector_path() {
        let (state, enables) = bench_like();
        let plan = LightingPlan::new(&state, &enables);
        assert!(!plan.color_material && plan.needs_half && !plan.local_viewer);
        assert!(plan.lights.len() == 1 && plan.lights[0].specular);
    }
}
