//! The texturing fragment stage: a unit's texture sampled at the fragment's coordinates
//! (s/q, t/q, the level of detail taken per 2x2 quad as softpipe takes it), then combined with
//! the fragment's colour by the unit's texture environment. It runs after the primary colour
//! is interpolated and before the secondary colour is added (GL 1.4 section 3.9); fog follows
//! in the rasterizer.
//!
//! The environment functions are GL's table 3.22 with the texel's base format (an RGB texel's
//! alpha, a luminance texel's RGB...), stated as Mesa states them (`calculate_derived_texenv`
//! in Mesa's `texstate.c` turns each mode into a combine of its sources).

use super::combine::{Combine, CombineInputs};
use super::layout::MAX_TEXTURE_SETS;
use crate::raster::{CubeQuadCoords, FragmentShader, Fragments, Lanes, QuadCoords, Texture, MAX_VARYINGS};
use std::sync::Arc;

/// A texture image's base internal format: which of its channels exist.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Red,
    Rgb,
    Rgba,
}

impl BaseFormat {
    /// The RGBA texel of stored channel values `c` (red holds luminance and intensity): the
    /// channels the format lacks read 0 (colour) and 1 (alpha), as GL's table 3.15 says.
    pub fn expand(self, c: [f32; 4]) -> [f32; 4] {
        match self {
            BaseFormat::Alpha => [0.0, 0.0, 0.0, c[3]],
            BaseFormat::Luminance => [c[0], c[0], c[0], 1.0],
            BaseFormat::LuminanceAlpha => [c[0], c[0], c[0], c[3]],
            BaseFormat::Intensity => [c[0]; 4],
            BaseFormat::Red => [c[0], 0.0, 0.0, 1.0],
            BaseFormat::Rgb => [c[0], c[1], c[2], 1.0],
            BaseFormat::Rgba => c,
        }
    }

    fn has_color(self) -> bool {
        self != BaseFormat::Alpha
    }

    fn has_alpha(self) -> bool {
        matches!(self, BaseFormat::Alpha | BaseFormat::LuminanceAlpha | BaseFormat::Intensity | BaseFormat::Rgba)
    }
}

/// GL_TEXTURE_ENV_MODE.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnvMode {
    Modulate,
    Decal,
    Blend,
    Replace,
    Add,
}

/// A unit's texture environment, with the base format of the texture it applies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextureEnv {
    pub mode: EnvMode,
    pub base: BaseFormat,
    /// GL_TEXTURE_ENV_COLOR, clamped to [0, 1].
    pub color: [f32; 4],
}

impl TextureEnv {
    /// The fragment colour `f` combined with texel `t` (its image's texels are stored expanded
    /// by their base format, [`BaseFormat::expand`]).
    #[inline]
    pub fn apply(&self, f: [f32; 4], t: [f32; 4]) -> [f32; 4] {
        let (color, alpha) = (self.base.has_color(), self.base.has_alpha());
        let rgb = |op: &dyn Fn(usize) -> f32| -> [f32; 3] { if color { std::array::from_fn(op) } else { [f[0], f[1], f[2]] } };
        let (c, a) = match self.mode {
            EnvMode::Replace => (rgb(&|i| t[i]), if alpha { t[3] } else { f[3] }),
            EnvMode::Modulate => (rgb(&|i| t[i] * f[i]), if alpha { t[3] * f[3] } else { f[3] }),
            EnvMode::Decal => match self.base {
                BaseFormat::Rgb | BaseFormat::Red => ([t[0], t[1], t[2]], f[3]),
                // Mesa's reading of the undefined cases: the fragment colour unchanged.
                BaseFormat::Rgba => (std::array::from_fn(|i| t[i] * t[3] + f[i] * (1.0 - t[3])), f[3]),
                _ => ([f[0], f[1], f[2]], f[3]),
            },
            EnvMode::Blend => {
                let k = self.color;
                let a = match self.base {
                    BaseFormat::Intensity => k[3] * t[3] + f[3] * (1.0 - t[3]),
                    _ if alpha => t[3] * f[3],
                    _ => f[3],
                };
                (rgb(&|i| k[i] * t[i] + f[i] * (1.0 - t[i])), a)
            }
            EnvMode::Add => {
                let a = match self.base {
                    BaseFormat::Intensity => t[3] + f[3],
                    _ if alpha => t[3] * f[3],
                    _ => f[3],
                };
                (rgb(&|i| t[i] + f[i]), a)
            }
        };
        clamped([c[0], c[1], c[2], a])
    }
}

/// Each unit's result is clamped, as fixed-point colours are.
#[inline(always)]
fn clamped(c: [f32; 4]) -> [f32; 4] {
    c.map(|x| x.clamp(0.0, 1.0))
}

/// One unit's texturing: where its coordinates are among the varyings, its texture, its
/// environment. Compared by value (the texture by its very images), once per state change.
#[derive(Clone, Debug, PartialEq)]
pub struct TexturingStage {
    /// The first of the unit's four coordinates (s, t, r, q).
    pub texcoords: usize,
    pub texture: Arc<Texture>,
    pub env: TextureEnv,
    /// GL_COMBINE's functions, in place of `env.mode` (its colour the constant): only
    /// [`CombinedShader`] runs them.
    pub combine: Option<Combine>,
}

/// The shader of a textured primitive whose primary colour is interpolated (varyings 0..4):
/// texturing, then the secondary colour (at `secondary`) added to RGB.
pub struct TexturedShader {
    pub stage: TexturingStage,
    pub secondary: Option<usize>,
}

impl FragmentShader for TexturedShader {
    const READS_DERIVATIVES: bool = true;

    #[inline(always)]
    fn shade<const L: usize>(&self, v: &[Lanes<L>; MAX_VARYINGS], fragments: &Fragments<L>, rgba: &mut [Lanes<L>; 4]) {
        let sampler = StageSampler::new(&self.stage, fragments);
        for k in 0..L {
            let primary = [v[0][k], v[1][k], v[2][k], v[3][k]];
            let mut color = self.stage.env.apply(primary, sampler.texel(v, k));
            if let Some(secondary) = self.secondary {
                (0..3).for_each(|c| color[c] += v[secondary + c][k]);
            }
            (0..4).for_each(|c| rgba[c][k] = color[c]);
        }
    }
}

/// How a stage's texture is sampled, chosen once per shaded group.
#[derive(Clone, Copy, PartialEq)]
enum SampleKind {
    Plain,
    Anisotropic,
    Depth,
    DepthAnisotropic,
    Cube,
    CubeAnisotropic,
    /// A depth cube map (its comparison's reference is q/q).
    CubeDepth,
    CubeDepthAnisotropic,
    Volume,
    VolumeAnisotropic,
}

impl SampleKind {
    fn of(texture: &Texture) -> SampleKind {
        match (texture.is_cube(), texture.is_volume(), texture.is_depth(), texture.is_anisotropic()) {
            (true, _, false, false) => SampleKind::Cube,
            (true, _, false, true) => SampleKind::CubeAnisotropic,
            (true, _, true, false) => SampleKind::CubeDepth,
            (true, _, true, true) => SampleKind::CubeDepthAnisotropic,
            (false, true, _, false) => SampleKind::Volume,
            (false, true, _, true) => SampleKind::VolumeAnisotropic,
            (false, false, true, false) => SampleKind::Depth,
            (false, false, true, true) => SampleKind::DepthAnisotropic,
            (false, false, false, true) => SampleKind::Anisotropic,
            (false, false, false, false) => SampleKind::Plain,
        }
    }
}

/// One stage's texel lookups over a group of fragments: the quads' coordinates it takes the
/// level of detail from (s, t, q, and r for cube maps and 3D textures).
struct StageSampler<'a, const L: usize> {
    stage: &'a TexturingStage,
    kind: SampleKind,
    quads: [[Lanes<L>; 3]; 4],
}

impl<'a, const L: usize> StageSampler<'a, L> {
    #[inline(always)]
    fn new(stage: &'a TexturingStage, fragments: &Fragments<L>) -> Self {
        let texture = &stage.texture;
        let at = stage.texcoords;
        let [s, t, q] = [at, at + 1, at + 3].map(|i| fragments.quad_values(i));
        let reads_r = texture.is_cube() || texture.is_volume();
        let r = if reads_r { fragments.quad_values(at + 2) } else { [[0.0; L]; 3] };
        StageSampler { stage, kind: SampleKind::of(texture), quads: [s, t, q, r] }
    }

    /// A sampler whose quads have the coordinates of `v` at each of their pixels.
    fn constant(stage: &'a TexturingStage, v: &[Lanes<L>; MAX_VARYINGS]) -> Self {
        let at = stage.texcoords;
        let [s, t, q, r] = [at, at + 1, at + 3, at + 2].map(|i| [v[i]; 3]);
        StageSampler { stage, kind: SampleKind::of(&stage.texture), quads: [s, t, q, r] }
    }

    /// The texel of fragment `k`, at s/q, t/q (and r/q for cube, 3D and depth textures).
    #[inline(always)]
    fn texel(&self, v: &[Lanes<L>; MAX_VARYINGS], k: usize) -> [f32; 4] {
        let at = self.stage.texcoords;
        let texture = &self.stage.texture;
        let q = v[at + 3][k];
        let (s, t) = (v[at][k] / q, v[at + 1][k] / q);
        match self.kind {
            SampleKind::Plain => texture.sample(s, t, texture.quad_lod(&self.quad_coords(k))),
            SampleKind::Cube => self.cube_texel(s, t, v[at + 2][k] / q, k),
            SampleKind::CubeDepth => self.cube_depth_texel([s, t, v[at + 2][k] / q], q / q, k),
            SampleKind::CubeDepthAnisotropic => self.cube_depth_anisotropic_texel([s, t, v[at + 2][k] / q], q / q, k),
            SampleKind::CubeAnisotropic => self.cube_anisotropic_texel([s, t, v[at + 2][k] / q], k),
            SampleKind::Volume => self.volume_texel(s, t, v[at + 2][k] / q, k),
            SampleKind::VolumeAnisotropic => self.volume_anisotropic_texel([s, t, v[at + 2][k] / q], k),
            SampleKind::Depth => self.depth_texel(s, t, v[at + 2][k] / q, k),
            SampleKind::DepthAnisotropic => self.depth_anisotropic_texel(s, t, v[at + 2][k] / q, k),
            SampleKind::Anisotropic => self.anisotropic_texel(s, t, k),
        }
    }

    /// The quad's s/q and t/q at fragment `k`.
    #[inline(always)]
    fn quad_coords(&self, k: usize) -> QuadCoords {
        let [s_quad, t_quad, q_quad, _] = &self.quads;
        let divided = |quad: &[Lanes<L>; 3]| std::array::from_fn(|c| quad[c][k] / q_quad[c][k]);
        QuadCoords { s: divided(s_quad), t: divided(t_quad) }
    }

    /// The quad's s/q, t/q and r/q at fragment `k`.
    #[inline(always)]
    fn quad_coords_str(&self, k: usize) -> CubeQuadCoords {
        let [s_quad, t_quad, q_quad, r_quad] = &self.quads;
        let divided = |quad: &[Lanes<L>; 3]| std::array::from_fn(|c| quad[c][k] / q_quad[c][k]);
        CubeQuadCoords { s: divided(s_quad), t: divided(t_quad), r: divided(r_quad) }
    }

    /// A cube map's texel: the direction and its quad's differences select the face and the
    /// level.
    #[inline(never)]
    fn cube_texel(&self, s: f32, t: f32, r: f32, k: usize) -> [f32; 4] {
        let texture = &self.stage.texture;
        texture.sample_cube(s, t, r, texture.cube_quad_lod(&self.quad_coords_str(k)))
    }

    /// A depth cube map's texel. Mesa's fixed-function program takes a cube map's reference
    /// from q and divides it by q as it divides the direction, so the reference is 1 (NaN for
    /// q = 0) whatever r is (measured on softpipe: GL_LEQUAL fails and GL_GEQUAL passes for
    /// any q against depths below 1).
    #[inline(never)]
    fn cube_depth_texel(&self, [s, t, r]: [f32; 3], reference: f32, k: usize) -> [f32; 4] {
        let texture = &self.stage.texture;
        texture.sample_cube_depth(s, t, r, reference, texture.cube_quad_lod(&self.quad_coords_str(k)))
    }

    /// A 3D texture's texel: the level from the steps of s, t and r across the quad.
    #[inline(never)]
    fn volume_texel(&self, s: f32, t: f32, r: f32, k: usize) -> [f32; 4] {
        let texture = &self.stage.texture;
        texture.sample_volume(s, t, r, texture.volume_quad_lod(&self.quad_coords_str(k)))
    }

    /// A depth texture's texel: the level of detail as for colours, the depth compared with r.
    #[inline(never)]
    fn depth_texel(&self, s: f32, t: f32, r: f32, k: usize) -> [f32; 4] {
        let texture = &self.stage.texture;
        texture.sample_depth(s, t, r, texture.quad_lod(&self.quad_coords(k)))
    }

    /// An anisotropically filtered depth texture's texel: filtered, then compared with r.
    #[inline(never)]
    fn depth_anisotropic_texel(&self, s: f32, t: f32, r: f32, k: usize) -> [f32; 4] {
        self.stage.texture.sample_depth_anisotropic(s, t, r, &self.quad_coords(k))
    }

    /// An anisotropically filtered depth cube map's texel, its reference as
    /// [`Self::cube_depth_texel`]'s.
    #[inline(never)]
    fn cube_depth_anisotropic_texel(&self, [s, t, r]: [f32; 3], reference: f32, k: usize) -> [f32; 4] {
        self.stage.texture.sample_cube_depth_anisotropic(s, t, r, reference, &self.quad_coords_str(k))
    }

    /// An anisotropically filtered cube map's texel: the quad's directions on their faces shape
    /// the filter.
    #[inline(never)]
    fn cube_anisotropic_texel(&self, [s, t, r]: [f32; 3], k: usize) -> [f32; 4] {
        self.stage.texture.sample_cube_anisotropic(s, t, r, &self.quad_coords_str(k))
    }

    /// An anisotropically filtered 3D texture's texel: the steps of s and t shape the filter.
    #[inline(never)]
    fn volume_anisotropic_texel(&self, [s, t, r]: [f32; 3], k: usize) -> [f32; 4] {
        self.stage.texture.sample_volume_anisotropic(s, t, r, &self.quad_coords(k))
    }

    /// An anisotropically filtered texel: the quad's derivatives shape the filter itself.
    #[inline(never)]
    fn anisotropic_texel(&self, s: f32, t: f32, k: usize) -> [f32; 4] {
        self.stage.texture.sample_anisotropic(s, t, &self.quad_coords(k))
    }
}

/// The shader of a primitive textured by two units or more: each unit's environment takes the
/// previous unit's result (the primary colour for the first, GL 1.3 section 3.8.13), then the
/// secondary colour is added.
pub struct MultiTexturedShader {
    pub stages: Vec<TexturingStage>,
    pub secondary: Option<usize>,
}

impl FragmentShader for MultiTexturedShader {
    const READS_DERIVATIVES: bool = true;

    #[inline(always)]
    fn shade<const L: usize>(&self, v: &[Lanes<L>; MAX_VARYINGS], fragments: &Fragments<L>, rgba: &mut [Lanes<L>; 4]) {
        let mut colors: [[f32; 4]; L] = std::array::from_fn(|k| [v[0][k], v[1][k], v[2][k], v[3][k]]);
        for stage in &self.stages {
            let sampler = StageSampler::new(stage, fragments);
            for (k, color) in colors.iter_mut().enumerate() {
                *color = stage.env.apply(*color, sampler.texel(v, k));
            }
        }
        for (k, mut color) in colors.into_iter().enumerate() {
            if let Some(secondary) = self.secondary {
                (0..3).for_each(|c| color[c] += v[secondary + c][k]);
            }
            (0..4).for_each(|c| rgba[c][k] = color[c]);
        }
    }
}

/// The shader of a primitive textured by units of which one or more combine (GL_COMBINE):
/// every unit's texel is taken first, since a combine may read another unit's (the 1.4
/// crossbar), then each unit's environment takes the previous unit's result, and the
/// secondary colour is added.
pub struct CombinedShader {
    pub stages: Vec<TexturingStage>,
    pub secondary: Option<usize>,
}

impl FragmentShader for CombinedShader {
    const READS_DERIVATIVES: bool = true;

    #[inline(always)]
    fn shade<const L: usize>(&self, v: &[Lanes<L>; MAX_VARYINGS], fragments: &Fragments<L>, rgba: &mut [Lanes<L>; 4]) {
        let stages = &self.stages[..self.stages.len().min(MAX_TEXTURE_SETS)];
        let mut texels = [[[0.0f32; 4]; MAX_TEXTURE_SETS]; L];
        for (i, stage) in stages.iter().enumerate() {
            let sampler = StageSampler::new(stage, fragments);
            (0..L).for_each(|k| texels[k][i] = sampler.texel(v, k));
        }
        for (k, texels) in texels.iter().enumerate() {
            let primary = [v[0][k], v[1][k], v[2][k], v[3][k]];
            let mut color = environments(stages, primary, &texels[..stages.len()]);
            if let Some(secondary) = self.secondary {
                (0..3).for_each(|c| color[c] += v[secondary + c][k]);
            }
            (0..4).for_each(|c| rgba[c][k] = color[c]);
        }
    }
}

/// Each stage's environment (or combine) in order on fragment colour `primary`, the stages'
/// texels `texels`.
#[inline(always)]
fn environments(stages: &[TexturingStage], primary: [f32; 4], texels: &[[f32; 4]]) -> [f32; 4] {
    let mut color = primary;
    for (i, stage) in stages.iter().enumerate() {
        color = match &stage.combine {
            Some(combine) => clamped(combine.apply(&CombineInputs { previous: color, primary, texels }, stage.env.color)),
            None => stage.env.apply(color, texels[i]),
        };
    }
    color
}

/// The texturing of a pixel rectangle's fragments (glBitmap, glDrawPixels, glCopyPixels): they
/// all have the raster position's texture coordinates, so each unit's texel is one for the
/// whole rectangle, taken as at a quad whose pixels all have those coordinates (no steps: the
/// magnification filter, or GL_TEXTURE_MIN_LOD's level), as softpipe's textured quads take it.
pub struct RectangleTexturing {
    stages: Vec<TexturingStage>,
    texels: Vec<[f32; 4]>,
}

impl RectangleTexturing {
    /// `stages`, each reading its coordinates from `coords` at its `texcoords`.
    pub fn new(stages: Vec<TexturingStage>, coords: &[f32; MAX_VARYINGS]) -> RectangleTexturing {
        let v: [Lanes<1>; MAX_VARYINGS] = coords.map(|c| [c]);
        let texels = stages.iter().map(|stage| StageSampler::constant(stage, &v).texel(&v, 0)).collect();
        RectangleTexturing { stages, texels }
    }

    /// A fragment of colour `primary`, textured.
    pub fn apply(&self, primary: [f32; 4]) -> [f32; 4] {
        environments(&self.stages, primary, &self.texels)
    }
}
