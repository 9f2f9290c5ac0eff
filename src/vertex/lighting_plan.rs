//! The lighting equation, planned once per state change and evaluated per vertex or per pixel.
//!
//! The arithmetic follows the program Mesa generates for fixed-function lighting
//! (ffvertex_prog.c, run by softpipe in f32): unit vectors by multiplying with 1/sqrt of the
//! squared length, the half vector of an infinite viewer as normalize(L + (0, 0, 1)), distance
//! attenuation as 1 / (kc + kl d + kq d^2) with d = 1 / (1/sqrt(|VP|^2)), the spot factor as
//! (-L . s)^e when it is strictly above cos(cutoff), LIT's max(n.L, 0) and
//! (n.L > 0 ? max(n.H, 0)^shininess : 0), and the terms summed in Mesa's order: scene colour, then
//! per light ambient, diffuse, specular. Directional lights have no distance attenuation, and
//! their spot factor (GL's, and softpipe's: -P is the direction from the light to every vertex)
//! is the same at every vertex; the alpha is the diffuse material's alpha.
//!
//! The plan keeps only what the state needs: enabled lights, attenuation and spot factors only
//! where they can differ from 1, the half vector only where a specular term can be non-zero and
//! the shininess is not 0, the back face only under two-sided lighting.

use super::{LightingInputs, LitColors, Material, Tracked, BACK, FRONT, MAX_LIGHTS};
use crate::vertex::transform::clamp_color;
use glam::{Vec3, Vec4};
use std::array::from_fn;

#[path = "lighting_directional.rs"]
mod directional;
#[path = "lighting_lanes.rs"]
mod lanes;
#[path = "pixel_shader.rs"]
mod pixel_shader;
#[cfg(test)]
pub(crate) use lanes::fixtures;
pub use lanes::Vec3Lanes;
pub use pixel_shader::PixelLightingShader;

/// Which lights are on (GL_LIGHTi), and which material colours of each face follow the
/// current colour (none unless GL_COLOR_MATERIAL is on).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LightEnables {
    pub lights: [bool; MAX_LIGHTS],
    /// Indexed by [`FRONT`] and [`BACK`].
    pub tracked: [Tracked; 2],
}

/// A light's colours times one face's material colours (GL's light products).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Products {
    ambient: Vec4,
    diffuse: Vec4,
    specular: Vec4,
}

impl Products {
    fn new(light: &LightColors, material: &Material) -> Self {
        Products {
            ambient: light.ambient * material.ambient,
            diffuse: light.diffuse * material.diffuse,
            specular: light.specular * material.specular,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct LightColors {
    ambient: Vec4,
    diffuse: Vec4,
    specular: Vec4,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Spot {
    /// Unit spot direction in eye space.
    direction: Vec3,
    /// cos(cutoff), never below 0 (cutoffs are at most 90 degrees).
    cos_cutoff: f32,
    exponent: f32,
}

impl Spot {
    /// The spot factor at a vertex whose unit vector towards the light is `to_light`.
    #[inline(always)]
    fn factor(&self, to_light: Vec3) -> f32 {
        let c = dot3(-to_light, self.direction);
        if self.cos_cutoff < c { pow(c, self.exponent) } else { 0.0 }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Geometry {
    /// w = 0: a fixed unit vector towards the light, the fixed half vector of an infinite
    /// viewer, and the spot factor (the same at every vertex) unless the cutoff is 180.
    Directional { to_light: Vec3, infinite_half: Vec3, spot: Option<f32> },
    /// w != 0: the light's position divided by w, with the factors that are not identically 1.
    Positional { position: Vec3, attenuation: Option<Vec3>, spot: Option<Spot> },
}

#[derive(Clone, Debug, PartialEq)]
struct PlannedLight {
    geometry: Geometry,
    colors: LightColors,
    /// Precomputed per face, used unless GL_COLOR_MATERIAL tracks a material colour.
    products: [Products; 2],
    /// Whether the specular term can be non-zero on a lit face.
    specular: bool,
}

/// Where a vertex's light direction, half vector and attenuation come from.
struct LightRay {
    to_light: Vec3,
    half: Option<Vec3>,
    attenuation: Option<f32>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct FacePlan {
    material: Material,
    /// Emission plus material ambient times global ambient, alpha from the diffuse material.
    scene: Vec4,
    tracked: Tracked,
}

/// The lighting work chosen once per state change.
#[derive(Clone, Debug, PartialEq)]
pub struct LightingPlan {
    lights: Vec<PlannedLight>,
    faces: [FacePlan; 2],
    global_ambient: Vec4,
    face_count: usize,
    separate_specular: bool,
    local_viewer: bool,
    /// Some face's shininess is not 0 and some light has a specular term.
    needs_half: bool,
    color_material: bool,
}

impl LightingPlan {
    pub fn new(state: &LightingInputs, enables: &LightEnables) -> Self {
        let face_count = if state.model.two_side { 2 } else { 1 };
        let global_ambient = state.model.ambient;
        let faces = [FRONT, BACK].map(|f| {
            let material = state.materials[f];
            FacePlan { material, scene: scene_color(&material, global_ambient), tracked: enables.tracked[f] }
        });
        let lights: Vec<PlannedLight> = (0..MAX_LIGHTS)
            .filter(|&i| enables.lights[i])
            .map(|i| plan_light(&state.lights[i], &faces, face_count))
            .collect();
        let shiny = faces[..face_count].iter().any(|f| f.material.shininess != 0.0);
        let needs_half = shiny && lights.iter().any(|l| l.specular);
        LightingPlan {
            lights,
            faces,
            global_ambient,
            face_count,
            separate_specular: state.model.separate_specular,
            local_viewer: state.model.local_viewer,
            needs_half,
            color_material: faces.iter().any(|f| f.tracked.any()),
        }
    }

    pub fn two_sided(&self) -> bool {
        self.face_count == 2
    }

    pub fn separate_specular(&self) -> bool {
        self.separate_specular
    }

    /// Lights a point at eye position `eye` with eye-space normal `normal`; `color` is the
    /// current colour (used by GL_COLOR_MATERIAL).
    #[inline]
    pub fn light(&self, eye: Vec4, normal: Vec3, color: Vec4, out: &mut LitColors) {
        if self.color_material {
            self.evaluate(eye.truncate(), normal, &Tracking { plan: self, color }, out)
        } else {
            self.evaluate(eye.truncate(), normal, &Fixed { plan: self }, out)
        }
    }

    /// Per-pixel lighting (GL_PHONG_WIN) from interpolated inputs laid out as
    /// [`super::super::layout`] says: eye position, eye normal (renormalised here), vertex colour.
    pub fn shade_pixel(&self, v: &[f32; crate::raster::MAX_VARYINGS], back_facing: bool) -> [f32; 4] {
        use super::super::layout::pixel_lighting::*;
        let eye = Vec4::new(v[EYE_POSITION], v[EYE_POSITION + 1], v[EYE_POSITION + 2], 1.0);
        let normal = unit_or_zero(Vec3::new(v[EYE_NORMAL], v[EYE_NORMAL + 1], v[EYE_NORMAL + 2]));
        let color = Vec4::new(v[VERTEX_COLOR], v[VERTEX_COLOR + 1], v[VERTEX_COLOR + 2], v[VERTEX_COLOR + 3]);
        let mut lit = LitColors::default();
        self.light(eye, normal, color, &mut lit);
        let (primary, secondary) =
            if back_facing && self.two_sided() { (lit.back, lit.back_secondary) } else { (lit.front, lit.front_secondary) };
        // The secondary colour adds to RGB only.
        [primary.x + secondary.x, primary.y + secondary.y, primary.z + secondary.z, primary.w]
    }

    fn evaluate<M: MaterialSource>(&self, eye: Vec3, normal: Vec3, source: &M, out: &mut LitColors) {
        // The face count as a constant, so that the per-light loop over faces unrolls.
        if self.face_count == 2 {
            self.evaluate_faces::<M, 2>(eye, normal, source, out)
        } else {
            self.evaluate_faces::<M, 1>(eye, normal, source, out)
        }
    }

    #[inline(always)]
    fn evaluate_faces<M: MaterialSource, const FACES: usize>(&self, eye: Vec3, normal: Vec3, source: &M, out: &mut LitColors) {
        let eye_dir = if self.local_viewer { unit(eye) } else { Vec3::ZERO };
        let mut primary = [Vec4::ZERO; 2];
        let mut secondary = [Vec4::ZERO; 2];
        for face in 0..FACES {
            primary[face] = source.scene(face);
        }
        for light in &self.lights {
            let ray = self.ray(light, eye, eye_dir);
            let n_dot_l = dot3(normal, ray.to_light);
            let n_dot_h = ray.half.map(|h| dot3(normal, h));
            for face in 0..FACES {
                // The back face is lit with the negated normal.
                let sign = if face == FRONT { 1.0 } else { -1.0 };
                let shininess = self.faces[face].material.shininess;
                let (mut diffuse, mut specular) = lit(sign * n_dot_l, n_dot_h.map(|d| sign * d), shininess);
                let mut ambient = 1.0;
                if let Some(att) = ray.attenuation {
                    (ambient, diffuse, specular) = (att, diffuse * att, specular * att);
                }
                let products = source.products(light, face);
                let mut sum = products.ambient * ambient + primary[face];
                sum = products.diffuse * diffuse + sum;
                if light.specular {
                    if self.separate_specular {
                        secondary[face] = products.specular * specular + secondary[face];
                    } else {
                        sum = products.specular * specular + sum;
                    }
                }
                primary[face] = sum;
            }
        }
        let finish = |c: Vec4, face: usize| clamp_color(c.truncate().extend(source.diffuse_alpha(face)));
        out.front = finish(primary[FRONT], FRONT);
        // The secondary colour has no alpha of its own (only its RGB is added).
        let secondary_rgb = |c: Vec4| clamp_color(c.truncate().extend(0.0));
        out.front_secondary = secondary_rgb(secondary[FRONT]);
        if FACES == 2 {
            out.back = finish(primary[BACK], BACK);
            out.back_secondary = secondary_rgb(secondary[BACK]);
        }
    }

    #[inline(always)]
    fn ray(&self, light: &PlannedLight, eye: Vec3, eye_dir: Vec3) -> LightRay {
        let half_from = |to_light: Vec3| {
            if self.local_viewer { unit(to_light - eye_dir) } else { unit(to_light + Vec3::Z) }
        };
        match light.geometry {
            Geometry::Directional { to_light, infinite_half, spot } => {
                let half = (self.needs_half && light.specular)
                    .then(|| if self.local_viewer { half_from(to_light) } else { infinite_half });
                LightRay { to_light, half, attenuation: spot }
            }
            Geometry::Positional { position, attenuation, spot } => {
                let v = position - eye;
                let inv_dist = 1.0 / dot3(v, v).sqrt();
                let to_light = v * inv_dist;
                let spot_factor = spot.map(|s| s.factor(to_light));
                let distance_factor = attenuation.map(|k| {
                    let d = 1.0 / inv_dist;
                    1.0 / (k.x * (inv_dist * d) + k.y * d + k.z * (d * d))
                });
                let attenuation = match (distance_factor, spot_factor) {
                    (Some(d), Some(s)) => Some(d * s),
                    (d, s) => d.or(s),
                };
                let half = (self.needs_half && light.specular).then(|| half_from(to_light));
                LightRay { to_light, half, attenuation }
            }
        }
    }
}

/// The material colours of a vertex: the planned constants, or with GL_COLOR_MATERIAL some of
/// them replaced by the vertex colour. Chosen once per batch, so the per-vertex code is
/// specialised for each.
trait MaterialSource {
    fn scene(&self, face: usize) -> Vec4;
    fn products(&self, light: &PlannedLight, face: usize) -> Products;
    fn diffuse_alpha(&self, face: usize) -> f32;
}

struct Fixed<'a> {
    plan: &'a LightingPlan,
}

impl MaterialSource for Fixed<'_> {
    #[inline]
    fn scene(&self, face: usize) -> Vec4 {
        self.plan.faces[face].scene
    }
    #[inline]
    fn products(&self, light: &PlannedLight, face: usize) -> Products {
        light.products[face]
    }
    #[inline]
    fn diffuse_alpha(&self, face: usize) -> f32 {
        self.plan.faces[face].material.diffuse.w
    }
}

struct Tracking<'a> {
    plan: &'a LightingPlan,
    color: Vec4,
}

impl Tracking<'_> {
    fn material(&self, face: usize) -> Material {
        let f = &self.plan.faces[face];
        f.tracked.apply(&f.material, self.color)
    }
}

impl MaterialSource for Tracking<'_> {
    #[inline]
    fn scene(&self, face: usize) -> Vec4 {
        let f = &self.plan.faces[face];
        if f.tracked.ambient || f.tracked.diffuse || f.tracked.emission {
            scene_color(&self.material(face), self.plan.global_ambient)
        } else {
            f.scene
        }
    }
    #[inline]
    fn products(&self, light: &PlannedLight, face: usize) -> Products {
        if self.plan.faces[face].tracked.any() {
            Products::new(&light.colors, &self.material(face))
        } else {
            light.products[face]
        }
    }
    #[inline]
    fn diffuse_alpha(&self, face: usize) -> f32 {
        self.material(face).diffuse.w
    }
}

/// Emission + material ambient * global ambient; alpha is the diffuse alpha.
fn scene_color(m: &Material, global_ambient: Vec4) -> Vec4 {
    (global_ambient * m.ambient + m.emission).truncate().extend(m.diffuse.w)
}

fn plan_light(light: &super::Light, faces: &[FacePlan; 2], face_count: usize) -> PlannedLight {
    let colors = LightColors { ambient: light.ambient, diffuse: light.diffuse, specular: light.specular };
    let products = faces.map(|f| Products::new(&colors, &f.material));
    let light_specular = light.specular.truncate() != Vec3::ZERO;
    let specular = light_specular
        && faces[..face_count].iter().any(|f| f.tracked.specular || f.material.specular.truncate() != Vec3::ZERO);
    PlannedLight { geometry: plan_geometry(light), colors, products, specular }
}

fn plan_geometry(light: &super::Light) -> Geometry {
    let p = light.position;
    let spot = (light.spot_cutoff != 180.0).then(|| Spot {
        direction: unit_or_zero(light.spot_direction),
        // In f64 as Mesa does, then to f32.
        cos_cutoff: ((light.spot_cutoff as f64).to_radians().cos() as f32).max(0.0),
        exponent: light.spot_exponent,
    });
    if p.w == 0.0 {
        let to_light = unit_or_zero(p.truncate());
        let spot = spot.map(|s| s.factor(to_light));
        return Geometry::Directional { to_light, infinite_half: unit_or_zero(to_light + Vec3::Z), spot };
    }
    let inv_w = 1.0 / p.w;
    let position = p.truncate() * inv_w;
    let attenuation = (light.attenuation != Vec3::new(1.0, 0.0, 0.0)).then_some(light.attenuation);
    Geometry::Positional { position, attenuation, spot }
}

/// ARB LIT: the diffuse factor max(n.L, 0) and the specular factor, 0 on the unlit side.
/// Without a half vector (shininess 0 everywhere) the specular factor is 0^0 = 1.
///
/// Both stay finite: a huge unnormalized normal (1e30) makes (n.H)^s overflow to infinity, and
/// infinity times a zero material or light channel is NaN, which would turn a channel exact
/// arithmetic saturates into 0 (softpipe's result). Capped at f32::MAX the factor still
/// saturates every channel it multiplies by a positive colour, and 0 stays 0
/// (tests/extremes_exact.rs, huge_normal_1e30_no_blue_specular).
#[inline]
fn lit(n_dot_l: f32, n_dot_h: Option<f32>, shininess: f32) -> (f32, f32) {
    let diffuse = n_dot_l.max(0.0).min(f32::MAX);
    let specular = if n_dot_l > 0.0 {
        match n_dot_h {
            Some(d) => pow(d.max(0.0), shininess).min(f32::MAX),
            None => 1.0,
        }
    } else {
        0.0
    };
    (diffuse, specular)
}

/// x^y in f32: [`libm_pow`]'s result, mostly without calling libm (see [`pow_lanes`]).
#[inline]
fn pow(x: f32, y: f32) -> f32 {
    pow_lanes(&[x], y)[0]
}

/// x^y in f32, evaluated in f64 and rounded once, so that the result does not depend on which
/// libm variant (FMA or not) the machine picks. 0^0 is 1, as in GL. Out of line: LLVM takes its
/// pow intrinsic for free to evaluate, and hoisted it out of the branches that need it (onto
/// every light of every vertex).
#[inline(never)]
fn libm_pow(x: f32, y: f32) -> f32 {
    (x as f64).powf(y as f64) as f32
}

/// The relative margin around a power by repeated squaring (within 2^-46 of the exact value)
/// inside which it must round to one f32 to be taken instead of libm's (see [`pow_lanes`]).
const POW_MARGIN: f64 = 1.0 / (1u64 << 40) as f64;

/// [`libm_pow`] for L values and one exponent, bit for bit.
///
/// An integer exponent n in 0..=128 (every shininess and spot exponent lecture code sets) is
/// computed by repeated squaring in f64. Each product rounds once, so the result is within
/// (n - 1) * 2^-53 < 2^-46 of the exact x^n, relatively (or underflows to where every candidate
/// rounds to an f32 zero); libm's pow is within one f64 ulp (2^-52) of it. So when the whole
/// interval fast * (1 -+ 2^-40) rounds to one f32, the exact value, libm's result and the fast
/// one all round to that f32. Only when that interval straddles an f32 rounding boundary (about
/// once in 2^16 values) does the lane call libm.
#[inline(always)]
fn pow_lanes<const L: usize>(x: &[f32; L], exponent: f32) -> [f32; L] {
    let n = exponent as u32;
    if n as f32 != exponent || n > 128 {
        return from_fn(|k| libm_pow(x[k], exponent));
    }
    let mut base: [f64; L] = from_fn(|k| x[k] as f64);
    let mut power = [1.0f64; L];
    let mut bits = n;
    while bits != 0 {
        if bits & 1 != 0 {
            power = from_fn(|k| power[k] * base[k]);
        }
        bits >>= 1;
        if bits != 0 {
            base = from_fn(|k| base[k] * base[k]);
        }
    }
    // Plain loops: through from_fn the conversions and comparisons were made lane by lane.
    let (mut low, mut high, mut settled) = ([0.0f32; L], [0.0f32; L], [false; L]);
    for k in 0..L {
        low[k] = (power[k] * (1.0 - POW_MARGIN)) as f32;
        high[k] = (power[k] * (1.0 + POW_MARGIN)) as f32;
    }
    let mut all_settled = true;
    for k in 0..L {
        settled[k] = low[k] == high[k];
        all_settled &= settled[k];
    }
    let mut result = low;
    if !all_settled {
        pow_unsettled_lanes(x, exponent, &settled, &mut result);
    }
    result
}

/// The lanes whose fast power lies too near an f32 rounding boundary, through libm.
#[cold]
#[inline(never)]
fn pow_unsettled_lanes<const L: usize>(x: &[f32; L], exponent: f32, settled: &[bool; L], result: &mut [f32; L]) {
    for k in 0..L {
        if !settled[k] {
            result[k] = libm_pow(x[k], exponent);
        }
    }
}

/// The dot product summed left to right, as the vertex program's DP3 does.
#[inline]
fn dot3(a: Vec3, b: Vec3) -> f32 {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// v / |v| as the vertex program computes it: v times 1/sqrt(v.v).
#[inline]
fn unit(v: Vec3) -> Vec3 {
    v * (1.0 / dot3(v, v).sqrt())
}

/// [`unit`], leaving a zero vector zero rather than NaN.
#[inline]
fn unit_or_zero(v: Vec3) -> Vec3 {
    let len2 = dot3(v, v);
    if len2 > 0.0 { v * (1.0 / len2.sqrt()) } else { v }
}

#[cfg(test)]
mod tests {
    use crate::vertex::layout::pixel_lighting::{EYE_NORMAL, EYE_POSITION, VERTEX_COLOR};
    use super::*;
    use crate::raster::MAX_VARYINGS;

    /// Light 0 only, directional from +z, with the lecture's white light.
    fn state() -> LightingInputs {
        let mut s = LightingInputs::default();
        s.model.ambient = Vec4::ZERO;
        s.materials[FRONT].diffuse = Vec4::new(0.0, 1.0, 0.0, 1.0);
        s.materials[BACK].diffuse = Vec4::new(1.0, 0.0, 0.0, 0.5);
        s.materials[FRONT].ambient = Vec4::ZERO;
        s.materials[BACK].ambient = Vec4::ZERO;
        s
    }

    fn light0() -> LightEnables {
        let mut e = LightEnables::default();
        e.lights[0] = true;
        e
    }

    fn pixel_inputs(eye: Vec3, normal: Vec3, color: Vec4) -> [f32; MAX_VARYINGS] {
        let mut v = [0.0; MAX_VARYINGS];
        v[EYE_POSITION..EYE_POSITION + 3].copy_from_slice(&eye.to_array());
        v[EYE_NORMAL..EYE_NORMAL + 3].copy_from_slice(&normal.to_array());
        v[VERTEX_COLOR..VERTEX_COLOR + 4].copy_from_slice(&color.to_array());
        v
    }

    #[test]
    fn two_sided_back_faces_use_the_back_material_and_the_negated_normal() {
        let mut s = state();
        s.model.two_side = true;
        let plan = LightingPlan::new(&s, &light0());
        // A normal facing away from the light: dark in front, lit from behind.
        let v = pixel_inputs(Vec3::new(0.0, 0.0, -3.0), Vec3::new(0.0, 0.0, -2.0), Vec4::ONE);
        assert_eq!(plan.shade_pixel(&v, true), [1.0, 0.0, 0.0, 0.5]);
        assert_eq!(plan.shade_pixel(&v, false), [0.0, 0.0, 0.0, 1.0]);
        // One-sided lighting ignores facing.
        let one_sided = LightingPlan::new(&state(), &light0());
        assert_eq!(one_sided.shade_pixel(&v, true), [0.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn per_pixel_colour_material_uses_the_interpolated_colour() {
        let mut enables = light0();
        enables.tracked = [Tracked::AMBIENT_AND_DIFFUSE; 2];
        let plan = LightingPlan::new(&state(), &enables);
        let v = pixel_inputs(Vec3::new(0.0, 0.0, -3.0), Vec3::Z, Vec4::new(0.25, 0.5, 0.75, 1.0));
        assert_eq!(plan.shade_pixel(&v, false), [0.25, 0.5, 0.75, 1.0]);
    }

    #[test]
    fn per_pixel_and_per_vertex_lighting_agree_at_the_same_inputs() {
        let mut s = state();
        s.lights[0].position = Vec4::new(1.0, 2.0, 0.5, 1.0);
        s.lights[0].spot_cutoff = 40.0;
        s.lights[0].spot_direction = Vec3::new(-0.2, -1.0, -1.0);
        s.lights[0].spot_exponent = 3.0;
        s.lights[0].attenuation = Vec3::new(0.5, 0.1, 0.02);
        s.materials[FRONT].specular = Vec4::new(0.5, 0.5, 0.5, 1.0);
        s.materials[FRONT].shininess = 20.0;
        s.model.local_viewer = true;
        s.model.separate_specular = true;
        let plan = LightingPlan::new(&s, &light0());
        let (eye, normal) = (Vec3::new(0.1, -0.3, -2.0), Vec3::new(0.3, 0.8, 0.52).normalize());
        let mut lit = LitColors::default();
        plan.light(eye.extend(1.0), normal, Vec4::ONE, &mut lit);
        assert!(lit.front.y > 0.0 && lit.front_secondary.x > 0.0, "inside the cone, lit: {lit:?}");
        let sum = lit.front + lit.front_secondary;
        assert_eq!(plan.shade_pixel(&pixel_inputs(eye, normal, Vec4::ONE), false), [sum.x, sum.y, sum.z, lit.front.w]);
    }

    #[test]
    fn outside_the_spot_cone_even_the_light_s_ambient_is_cut_off() {
        let mut s = state();
        s.materials[FRONT].ambient = Vec4::ONE;
        s.lights[0].ambient = Vec4::new(0.5, 0.5, 0.5, 1.0);
        s.lights[0].position = Vec4::new(0.0, 0.0, 0.0, 1.0);
        s.lights[0].spot_cutoff = 10.0;
        let plan = LightingPlan::new(&s, &light0());
        let mut lit = LitColors::default();
        plan.light(Vec4::new(0.0, 0.0, -5.0, 1.0), Vec3::Z, Vec4::ONE, &mut lit);
        assert_eq!(lit.front.truncate(), Vec3::new(0.5, 1.0, 0.5), "inside: ambient + diffuse");
        plan.light(Vec4::new(5.0, 0.0, -1.0, 1.0), Vec3::Z, Vec4::ONE, &mut lit);
        assert_eq!(lit.front.truncate(), Vec3::ZERO, "outside: nothing");
    }

    #[test]
    fn the_plan_skips_what_the_state_does_not_need() {
        let s = state();
        let plan = LightingPlan::new(&s, &LightEnables::default());
        assert!(plan.lights.is_empty(), "no enabled light, no light work");
        let plan = LightingPlan::new(&s, &light0());
        assert!(!plan.lights[0].specular, "black specular material: no specular term");
        assert!(!plan.needs_half);
        assert!(matches!(plan.lights[0].geometry, Geometry::Directional { .. }));
        let mut s = state();
        s.lights[0].position = Vec4::new(0.0, 1.0, 0.0, 1.0);
        let plan = LightingPlan::new(&s, &light0());
        assert!(matches!(plan.lights[0].geometry, Geometry::Positional { attenuation: None, spot: None, .. }));
        assert!(!plan.two_sided());
    }

    #[test]
    fn integer_powers_equal_libm_bit_for_bit() {
        let mut seed = 0xD1B5_4A32_D192_ED03u64;
        let mut range = |lo: f32, hi: f32| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            lo + (hi - lo) * ((seed >> 40) as f32 / (1u64 << 24) as f32)
        };
        let edges = [0.0, -0.0, 1.0, 1.0 - f32::EPSILON / 2.0, 1.0 + f32::EPSILON, f32::MIN_POSITIVE, 1e-45, 0.5, 2.0];
        for n in 0..=128 {
            let exponent = n as f32;
            for round in 0..2000 {
                let x: [f32; 4] = if round == 0 {
                    from_fn(|k| edges[k])
                } else if round == 1 {
                    from_fn(|k| edges[4 + k])
                } else {
                    // Near 1 matters most: that is where a highlight's power is far from 0.
                    let lo = if round % 2 == 0 { 0.0 } else { 0.95 };
                    from_fn(|_| range(lo, 1.0001))
                };
                let fast = pow_lanes(&x, exponent);
                for k in 0..4 {
                    assert_eq!(fast[k].to_bits(), libm_pow(x[k], exponent).to_bits(), "{}^{n}", x[k]);
                }
            }
        }
    }
}
