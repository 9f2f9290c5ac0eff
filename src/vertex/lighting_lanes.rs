//! The lighting equation for L points at once (vertices or fragments), struct-of-arrays, so
//! that the compiler turns the lane loops into SIMD.
//!
//! Every lane computes the same f32 operations in the same order as the one-point path
//! ([`LightingPlan::light`]), so its colours have exactly the bits that path gives: every
//! branch on the plan is taken once per group, outside the lane loops, and what differs per
//! lane is a select. The one expensive call, x^shininess, goes through [`super::pow_lanes`],
//! as the one-point path's does. Plans with colour material (whose material colours vary per
//! point) are not evaluated here.

use super::{dot3, pow_lanes, Geometry, LightingPlan, PlannedLight, BACK, FRONT};
use crate::raster::{clamp01, Lanes};
use crate::vertex::lighting::LitColors;
use glam::{Vec3, Vec4};
use std::array::from_fn;

/// A 3-vector per lane: `v[axis][lane]`.
pub type Vec3Lanes<const L: usize> = [Lanes<L>; 3];

/// One face's colour sums for L points, before clamping.
pub(super) struct FaceSums<const L: usize> {
    /// Scene colour plus each light's ambient, diffuse and (unless separate) specular terms.
    pub primary: Vec3Lanes<L>,
    /// The specular terms under GL_SEPARATE_SPECULAR_COLOR, else zero.
    pub secondary: Vec3Lanes<L>,
}

/// What the lighting sum reads of [`super::LightRay`] for L points: the normal's dot products
/// with the direction to the light and with the half vector.
struct RayLanes<const L: usize> {
    n_dot_l: Lanes<L>,
    n_dot_h: Option<Lanes<L>>,
    attenuation: Option<Lanes<L>>,
}

impl LightingPlan {
    /// Whether [`Self::light_lanes`] can light this plan's vertices (it cannot under colour
    /// material).
    pub fn lights_in_lanes(&self) -> bool {
        !self.color_material
    }

    /// Whether [`Self::light_lanes`] reads the eye positions: only a local viewer and
    /// positional lights need them (directional lights and an infinite viewer do not).
    pub fn reads_eye_position(&self) -> bool {
        self.local_viewer || self.lights.iter().any(|l| matches!(l.geometry, Geometry::Positional { .. }))
    }

    /// [`Self::light`] for L vertices at eye positions `eye` with eye normals `normal`, for plans
    /// that [`Self::lights_in_lanes`]. Without two-sided lighting the back colours are zero.
    #[inline(always)]
    pub fn light_lanes<const L: usize>(&self, eye: &Vec3Lanes<L>, normal: &Vec3Lanes<L>) -> [LitColors; L] {
        debug_assert!(self.lights_in_lanes());
        let mut out = [LitColors::default(); L];
        if self.two_sided() {
            let [front, back] = self.sum_lanes(eye, normal, [FRONT, BACK]);
            self.finish_lanes(&front, FRONT, &mut out, |c| (&mut c.front, &mut c.front_secondary));
            self.finish_lanes(&back, BACK, &mut out, |c| (&mut c.back, &mut c.back_secondary));
        } else {
            let [front] = self.sum_lanes(eye, normal, [FRONT]);
            self.finish_lanes(&front, FRONT, &mut out, |c| (&mut c.front, &mut c.front_secondary));
        }
        out
    }

    /// Clamps one face's sums into its primary and secondary colours of each lane (the
    /// `finish` and `secondary_rgb` of [`Self::light`]).
    #[inline(always)]
    fn finish_lanes<const L: usize>(
        &self,
        sums: &FaceSums<L>,
        face: usize,
        out: &mut [LitColors; L],
        colours: impl Fn(&mut LitColors) -> (&mut Vec4, &mut Vec4),
    ) {
        let alpha = clamp01(self.faces[face].material.diffuse.w);
        // Clamped in lanes first (plain loops, which become vector code), then gathered per
        // point.
        let (mut primary, mut secondary) = (sums.primary, sums.secondary);
        for c in 0..3 {
            for k in 0..L {
                primary[c][k] = clamp01(primary[c][k]);
                secondary[c][k] = clamp01(secondary[c][k]);
            }
        }
        for (k, lit) in out.iter_mut().enumerate() {
            let (lit_primary, lit_secondary) = colours(lit);
            *lit_primary = Vec4::new(primary[0][k], primary[1][k], primary[2][k], alpha);
            // The secondary colour has no alpha of its own (only its RGB is added).
            *lit_secondary = Vec4::new(secondary[0][k], secondary[1][k], secondary[2][k], 0.0);
        }
    }

    /// The unclamped colour sums of the faces `faces` (each FRONT or BACK) for L points at eye
    /// positions `eye` with eye normals `normal`: the loop of [`Self::light`] in lanes.
    #[inline(always)]
    pub(super) fn sum_lanes<const L: usize, const FACES: usize>(
        &self,
        eye: &Vec3Lanes<L>,
        normal: &Vec3Lanes<L>,
        faces: [usize; FACES],
    ) -> [FaceSums<L>; FACES] {
        debug_assert!(self.lights_in_lanes());
        let eye_dir = if self.local_viewer { unit_lanes(eye) } else { [[0.0; L]; 3] };
        let mut sums =
            from_fn(|i| FaceSums { primary: splat3(self.faces[faces[i]].scene.truncate()), secondary: [[0.0; L]; 3] });
        for light in &self.lights {
            let RayLanes { n_dot_l, n_dot_h, attenuation } = self.ray_lanes(light, eye, &eye_dir, normal);
            // By index over the constant face count, so that the loop unrolls.
            for i in 0..FACES {
                let (sum, face) = (&mut sums[i], faces[i]);
                // The back face is lit with the negated normal.
                let sign = if face == FRONT { 1.0 } else { -1.0 };
                let n_dot_l: Lanes<L> = from_fn(|k| sign * n_dot_l[k]);
                let n_dot_h = n_dot_h.map(|h| from_fn(|k| sign * h[k]));
                let (mut diffuse, mut specular) = lit_lanes(&n_dot_l, n_dot_h.as_ref(), self.faces[face].material.shininess);
                let products = &light.products[face];
                match attenuation {
                    Some(att) => {
                        add_scaled(&mut sum.primary, products.ambient.truncate(), &att);
                        diffuse = from_fn(|k| diffuse[k] * att[k]);
                        specular = from_fn(|k| specular[k] * att[k]);
                    }
                    // The ambient product times an attenuation of exactly 1.
                    None => add_scaled(&mut sum.primary, products.ambient.truncate(), &[1.0; L]),
                }
                add_scaled(&mut sum.primary, products.diffuse.truncate(), &diffuse);
                if light.specular {
                    // Not through a pointer chosen at run time, so that the sums can stay in registers.
                    if self.separate_specular {
                        add_scaled(&mut sum.secondary, products.specular.truncate(), &specular);
                    } else {
                        add_scaled(&mut sum.primary, products.specular.truncate(), &specular);
                    }
                }
            }
        }
        sums
    }

    /// [`Self::ray`] for L points at eye positions `eye`, dotted with their normals `normal`.
    #[inline(always)]
    fn ray_lanes<const L: usize>(&self, light: &PlannedLight, eye: &Vec3Lanes<L>, eye_dir: &Vec3Lanes<L>, normal: &Vec3Lanes<L>) -> RayLanes<L> {
        let wants_half = self.needs_half && light.specular;
        match light.geometry {
            // The direction (and, for an infinite viewer, the half vector) is the same for
            // every lane: dotted as a vector, not spread over lanes first, which the compiler
            // did one lane at a time.
            Geometry::Directional { to_light, infinite_half, spot } => {
                let n_dot_l = dot3_with(normal, to_light);
                let n_dot_h = match (wants_half, self.local_viewer) {
                    (false, _) => None,
                    (true, true) => Some(dot3_lanes(normal, &self.half_lanes(&splat3(to_light), eye_dir))),
                    (true, false) => Some(dot3_with(normal, infinite_half)),
                };
                RayLanes { n_dot_l, n_dot_h, attenuation: spot.map(|factor| [factor; L]) }
            }
            Geometry::Positional { position, attenuation, spot } => {
                let position = position.to_array();
                let v: Vec3Lanes<L> = from_fn(|c| from_fn(|k| position[c] - eye[c][k]));
                let dist2 = dot3_lanes(&v, &v);
                let inv_dist: Lanes<L> = from_fn(|k| 1.0 / dist2[k].sqrt());
                let to_light = from_fn(|c| from_fn(|k| v[c][k] * inv_dist[k]));
                let spot_factor = spot.map(|s| {
                    let from_light: Vec3Lanes<L> = from_fn(|c| from_fn(|k| -to_light[c][k]));
                    let c = dot3_lanes(&from_light, &splat3(s.direction));
                    let power = pow_lanes(&c, s.exponent);
                    let mut factor = [0.0; L];
                    for k in 0..L {
                        if s.cos_cutoff < c[k] {
                            factor[k] = power[k];
                        }
                    }
                    factor
                });
                let distance_factor = attenuation.map(|a| {
                    from_fn(|k| {
                        let inv_dist = inv_dist[k];
                        let d = 1.0 / inv_dist;
                        1.0 / (a.x * (inv_dist * d) + a.y * d + a.z * (d * d))
                    })
                });
                let attenuation = match (distance_factor, spot_factor) {
                    (Some(d), Some(s)) => Some(from_fn(|k| d[k] * s[k])),
                    (d, s) => d.or(s),
                };
                let n_dot_l = dot3_lanes(normal, &to_light);
                let n_dot_h = if wants_half { Some(dot3_lanes(normal, &self.half_lanes(&to_light, eye_dir))) } else { None };
                RayLanes { n_dot_l, n_dot_h, attenuation }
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
            unit_lanes(&from_fn(|c| from_fn(|k| to_light[c][k] + z[c])))
        }
    }
}

/// [`super::lit`] for L points.
#[inline(always)]
fn lit_lanes<const L: usize>(n_dot_l: &Lanes<L>, n_dot_h: Option<&Lanes<L>>, shininess: f32) -> (Lanes<L>, Lanes<L>) {
    // Comparisons and selects in plain loops, here and below: through from_fn they were
    // made lane by lane and gathered back.
    let mut diffuse = [0.0; L];
    for k in 0..L {
        diffuse[k] = n_dot_l[k].max(0.0).min(f32::MAX);
    }
    // A group wholly on the unlit side (common: half of every sphere) skips the power.
    let any_lit = n_dot_l.iter().fold(false, |any, &d| any | (d > 0.0));
    let lit_side_factor = match n_dot_h {
        Some(d) if any_lit => {
            let mut base = [0.0; L];
            for k in 0..L {
                base[k] = d[k].max(0.0);
            }
            let mut power = pow_lanes::<L>(&base, shininess);
            for p in &mut power {
                *p = p.min(f32::MAX);
            }
            power
        }
        Some(_) => [0.0; L],
        None => [1.0; L],
    };
    let mut specular = [0.0; L];
    for k in 0..L {
        if n_dot_l[k] > 0.0 {
            specular[k] = lit_side_factor[k];
        }
    }
    (diffuse, specular)
}

#[inline(always)]
fn splat3<const L: usize>(v: Vec3) -> Vec3Lanes<L> {
    [[v.x; L], [v.y; L], [v.z; L]]
}

/// [`dot3`] per lane: summed left to right.
#[inline(always)]
fn dot3_lanes<const L: usize>(a: &Vec3Lanes<L>, b: &Vec3Lanes<L>) -> Lanes<L> {
    let mut out = [0.0; L];
    for (k, d) in out.iter_mut().enumerate() {
        *d = dot3(Vec3::new(a[0][k], a[1][k], a[2][k]), Vec3::new(b[0][k], b[1][k], b[2][k]));
    }
    out
}

/// [`dot3`] of each lane of `a` with the one vector `b`.
#[inline(always)]
fn dot3_with<const L: usize>(a: &Vec3Lanes<L>, b: Vec3) -> Lanes<L> {
    let mut out = [0.0; L];
    for (k, d) in out.iter_mut().enumerate() {
        *d = dot3(Vec3::new(a[0][k], a[1][k], a[2][k]), b);
    }
    out
}

/// [`super::unit`] per lane.
#[inline(always)]
fn unit_lanes<const L: usize>(v: &Vec3Lanes<L>) -> Vec3Lanes<L> {
    let len2 = dot3_lanes(v, v);
    let inv_len: Lanes<L> = from_fn(|k| 1.0 / len2[k].sqrt());
    from_fn(|c| from_fn(|k| v[c][k] * inv_len[k]))
}

/// [`super::unit_or_zero`] per lane.
#[inline(always)]
pub(super) fn unit_or_zero_lanes<const L: usize>(v: &Vec3Lanes<L>) -> Vec3Lanes<L> {
    let len2 = dot3_lanes(v, v);
    let inv_len: Lanes<L> = from_fn(|k| 1.0 / len2[k].sqrt());
    // Plain loops: nested from_fn is sometimes compiled out of line here (a call per axis).
    let mut unit = *v;
    for axis in &mut unit {
        for k in 0..L {
            if len2[k] > 0.0 {
                axis[k] *= inv_len[k];
            }
        }
    }
    unit
}

/// sum += colour * weight per lane (glam's `Vec4 * f32 + Vec4`, RGB only).
#[inline(always)]
fn add_scaled<const L: usize>(sum: &mut Vec3Lanes<L>, colour: Vec3, weight: &Lanes<L>) {
    let colour = colour.to_array();
    // Plain loops (see lit_lanes).
    for c in 0..3 {
        for k in 0..L {
            sum[c][k] = colour[c] * weight[k] + sum[c][k];
        }
    }
}

/// Random inputs and plans for the tests that compare the lanes with the one-point path.
#[cfg(test)]
pub(crate) mod fixtures {
    use crate::vertex::lighting::{LightEnables, LightingInputs, Material, Tracked, BACK, FRONT};
    use glam::{Vec3, Vec4};

    /// xorshift64*: reproducible inputs without a dependency.
    pub struct Random(pub u64);

    impl Random {
        pub fn next(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
        }

        /// Uniform in [lo, hi).
        pub fn range(&mut self, lo: f32, hi: f32) -> f32 {
            lo + (hi - lo) * ((self.next() >> 40) as f32 / (1u64 << 24) as f32)
        }

        fn one_in(&mut self, n: u64) -> bool {
            self.next() % n == 0
        }

        /// A normal component: mostly ordinary, sometimes exactly zero, huge, tiny or not finite.
        pub fn normal_component(&mut self) -> f32 {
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

    /// Random colours for a material (a little emission) of `shininess`; the rest of `base`.
    fn random_material(r: &mut Random, shininess: f32, base: Material) -> Material {
        let (ambient, diffuse, specular) = (material_colour(r), material_colour(r), material_colour(r));
        Material { ambient, diffuse, specular, emission: material_colour(r) * 0.2, shininess, ..base }
    }

    /// Random colours (a dim ambient) for `light`, at `position`.
    fn random_light(r: &mut Random, light: &mut crate::vertex::lighting::Light, position: Vec4) {
        light.ambient = material_colour(r) * 0.3;
        light.diffuse = material_colour(r);
        light.specular = material_colour(r);
        light.position = position;
    }

    /// One white directional light with a white specular material of shininess 40: the `phong`
    /// bench scene's plan.
    pub fn bench_like() -> (LightingInputs, LightEnables) {
        let mut s = LightingInputs::default();
        s.lights[0].position = Vec4::new(1.0, 1.0, 1.0, 0.0);
        s.materials[FRONT].specular = Vec4::ONE;
        s.materials[FRONT].shininess = 40.0;
        let mut e = LightEnables::default();
        e.lights[0] = true;
        (s, e)
    }

    /// The `lights8` bench scene's plan (bench/spheres.c with LIGHTS=8): a directional light and
    /// seven attenuated positional ones, shininess 40.
    pub fn lights8() -> (LightingInputs, LightEnables) {
        let (mut s, mut e) = bench_like();
        s.lights[0].diffuse = Vec4::new(0.8, 0.8, 0.8, 1.0);
        s.lights[0].specular = s.lights[0].diffuse;
        s.materials[FRONT].specular = Vec4::new(0.6, 0.6, 0.6, 1.0);
        s.materials[FRONT].ambient = Vec4::new(0.35, 0.5, 0.6, 1.0);
        s.materials[FRONT].diffuse = s.materials[FRONT].ambient;
        for i in 1..8 {
            e.lights[i] = true;
            let a = 2.0 * std::f32::consts::PI * i as f32 / 7.0;
            let light = &mut s.lights[i];
            // Positions as glLight stores them under glTranslatef(0, 0, -13.5).
            light.position = Vec4::new(4.0 * a.cos(), 4.0 * a.sin(), 2.0 - 13.5, 1.0);
            light.diffuse = Vec4::new(0.2 + 0.1 * (i % 3) as f32, 0.15 * (i % 4) as f32, 0.3, 1.0);
            light.specular = light.diffuse;
            light.attenuation = Vec3::new(1.0, 0.1, 0.02);
        }
        (s, e)
    }

    /// Four lights: directional, positional with attenuation, two spots (an integer and a
    /// fractional exponent, one attenuated); local viewer and separate specular.
    pub fn several_lights(r: &mut Random) -> (LightingInputs, LightEnables) {
        let (mut s, mut e) = bench_like();
        s.materials[FRONT] = random_material(r, 17.0, s.materials[FRONT]);
        for i in 1..4 {
            e.lights[i] = true;
            let position = Vec4::new(r.range(-3.0, 3.0), r.range(-3.0, 3.0), r.range(-4.0, 2.0), 1.0);
            random_light(r, &mut s.lights[i], position);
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
    pub fn two_sided(r: &mut Random) -> (LightingInputs, LightEnables) {
        let (mut s, e) = bench_like();
        s.model.two_side = true;
        s.materials[FRONT].shininess = 0.0;
        s.materials[BACK].diffuse = material_colour(r);
        s.materials[BACK].specular = material_colour(r);
        s.materials[BACK].shininess = 12.5;
        (s, e)
    }

    /// [`several_lights`] lit on both sides, with a shiny back.
    pub fn two_sided_spots(r: &mut Random) -> (LightingInputs, LightEnables) {
        let (mut s, e) = several_lights(r);
        s.model.two_side = true;
        s.materials[BACK].specular = material_colour(r);
        s.materials[BACK].shininess = 33.0;
        (s, e)
    }

    /// Three directional lights (the last without a specular colour), an infinite viewer,
    /// separate specular, an emissive material of the largest shininess and a global ambient:
    /// the block shader's general case.
    pub fn directional_lights(r: &mut Random) -> (LightingInputs, LightEnables) {
        let (mut s, mut e) = bench_like();
        s.model.ambient = material_colour(r) * 0.3;
        s.model.separate_specular = true;
        s.materials[FRONT] = random_material(r, 128.0, s.materials[FRONT]);
        for i in 1..3 {
            e.lights[i] = true;
            let position = Vec4::new(r.range(-3.0, 3.0), r.range(-3.0, 3.0), r.range(-1.0, 2.0), 0.0);
            random_light(r, &mut s.lights[i], position);
        }
        s.lights[2].specular = Vec4::new(0.0, 0.0, 0.0, 1.0);
        (s, e)
    }

    pub fn colour_material() -> (LightingInputs, LightEnables) {
        let (s, mut e) = bench_like();
        e.tracked = [Tracked::AMBIENT_AND_DIFFUSE; 2];
        (s, e)
    }

    /// Directional with a local viewer and a black specular material (no specular term).
    pub fn matte_local_viewer() -> (LightingInputs, LightEnables) {
        let (mut s, e) = bench_like();
        s.materials[FRONT].specular = Vec4::new(0.0, 0.0, 0.0, 1.0);
        s.model.local_viewer = true;
        (s, e)
    }
}

#[cfg(test)]
mod tests {
    use super::fixtures::*;
    use super::*;

    fn random_points<const L: usize>(r: &mut Random) -> (Vec3Lanes<L>, Vec3Lanes<L>) {
        let eye = [(-4.0, 4.0), (-4.0, 4.0), (-8.0, 1.0)].map(|(lo, hi)| from_fn(|_| r.range(lo, hi)));
        let normal = from_fn(|_| from_fn(|_| r.normal_component()));
        (eye, normal)
    }

    fn check_vertex_lanes<const L: usize>(plan: &LightingPlan, r: &mut Random, name: &str) {
        for _ in 0..2000 {
            let (eye, normal) = random_points::<L>(r);
            let lanes = plan.light_lanes(&eye, &normal);
            for (k, got) in lanes.iter().enumerate() {
                let eye = Vec4::new(eye[0][k], eye[1][k], eye[2][k], 1.0);
                let normal = Vec3::new(normal[0][k], normal[1][k], normal[2][k]);
                let mut scalar = LitColors::default();
                plan.light(eye, normal, Vec4::ONE, &mut scalar);
                let bits = |c: &LitColors| [c.front, c.front_secondary, c.back, c.back_secondary].map(|v| v.to_array().map(f32::to_bits));
                assert_eq!(bits(got), bits(&scalar), "{name}, L = {L}, eye {eye}, normal {normal}: {got:?} != {scalar:?}");
            }
        }
    }

    #[test]
    fn vertex_lanes_equal_the_one_vertex_path_bit_for_bit() {
        let mut r = Random(0x2F1B_66C0_93AA_5E47);
        let plans = [
            ("one directional light", bench_like()),
            ("lights8", lights8()),
            ("spots, local viewer, separate specular", several_lights(&mut r)),
            ("two-sided", two_sided(&mut r)),
            ("two-sided spots", two_sided_spots(&mut r)),
            ("matte, local viewer", matte_local_viewer()),
        ];
        for (name, (state, enables)) in plans {
            let plan = LightingPlan::new(&state, &enables);
            assert!(plan.lights_in_lanes(), "{name}");
            check_vertex_lanes::<4>(&plan, &mut r, name);
            check_vertex_lanes::<8>(&plan, &mut r, name);
        }
    }

    #[test]
    fn colour_material_is_not_lit_in_lanes() {
        let (state, enables) = colour_material();
        assert!(!LightingPlan::new(&state, &enables).lights_in_lanes());
    }
}
