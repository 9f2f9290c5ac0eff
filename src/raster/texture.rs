//! Texture sampling, as softpipe samples (Mesa's `sp_tex_sample.c`): the level of detail of a
//! 2x2 quad from its texture coordinates' differences, the mipmap level or levels it selects,
//! the wrap of each coordinate to texel indices, and nearest or bilinear filtering of 8-bit
//! texels read as floats (`b * (1 / 255)`, as softpipe's tile cache converts them).
//!
//! Whatever the coordinates (NaN, infinity, 1e30) or the level of detail, every texel index is
//! clamped into its image or names the border colour: an image is never read out of bounds.

use super::resources::Image;
use super::DepthFunc;
use std::sync::Arc;

/// How a coordinate outside [0, 1] maps to texels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrap {
    Repeat,
    /// GL_CLAMP: linear filtering near the edge blends in the border colour.
    Clamp,
    ClampToEdge,
    ClampToBorder,
    MirroredRepeat,
}

/// Filtering within one level.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    Nearest,
    Linear,
}

/// Filtering between levels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MipFilter {
    /// The base level alone.
    None,
    Nearest,
    Linear,
}

/// How a texture is sampled: its filters, wraps, border colour and level-of-detail limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SamplerState {
    pub min_filter: Filter,
    pub mip_filter: MipFilter,
    pub mag_filter: Filter,
    /// The wrap of s, t and r (r for 3D textures alone).
    pub wrap: [Wrap; 3],
    pub border: [f32; 4],
    /// Added to every quad's level of detail (the texture's and the unit's together).
    pub lod_bias: f32,
    pub min_lod: f32,
    pub max_lod: f32,
}

/// A texture's images, the base level first, and how they are sampled.
#[derive(Clone, Debug)]
pub struct Texture {
    /// The base level and the levels after it that the mipmap filters may select (at least one);
    /// a cube map's six faces one after the other, `per_face` levels each.
    levels: Vec<Arc<Image>>,
    per_face: usize,
    /// A 1D texture reads row 0 alone: t neither wraps nor selects.
    one_dimensional: bool,
    /// A 3D texture's slices in each level (each level's image holds them one below the
    /// other); empty for the other textures.
    slices: Vec<usize>,
    sampler: SamplerState,
    depth: Option<DepthSampling>,
    /// GL_TEXTURE_MAX_ANISOTROPY_EXT above 1 with a linear mipmap filter: softpipe's
    /// elliptical weighted average ([`Self::sample_anisotropic`]).
    anisotropy: Option<f32>,
}

/// The entries of softpipe's table of EWA weights.
const EWA_TABLE: std::ops::Range<usize> = 0..1024;

/// The widest ellipse bounding box [`Texture::ewa`] scans, in texels.
const EWA_MAX_SPAN: f32 = 1024.0;

/// softpipe's `weightLut[i]`: exp(-2 r^2), r^2 = i / 1023, in float.
#[inline]
fn ewa_weight(i: usize) -> f32 {
    let r2 = i as f32 / (EWA_TABLE.len() - 1) as f32;
    (-2.0 * r2).exp()
}

/// GL_DEPTH_TEXTURE_MODE: the channels a depth (or its comparison) fills.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DepthMode {
    Luminance,
    Intensity,
    Alpha,
    /// GL_RED (GL 3.0's, which Mesa takes in any context).
    Red,
}

/// How a depth texture is read (GL 1.4's depth textures and GL_ARB_shadow).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthSampling {
    /// GL_COMPARE_R_TO_TEXTURE's function (`r OP depth`), `None` for the depth itself.
    pub compare: Option<DepthFunc>,
    pub mode: DepthMode,
    /// The stored value of depth 1.0 (2^bits - 1).
    pub max: u32,
}

impl DepthSampling {
    /// The colour of filtered depth `d` at reference `r`: compared, or `d` itself, spread by
    /// the mode.
    #[inline]
    fn finish(self, d: f32, r: f32) -> [f32; 4] {
        let value = match self.compare {
            Some(func) => {
                if func.passes(clamp(r, 0.0, 1.0), d) { 1.0 } else { 0.0 }
            }
            None => d,
        };
        match self.mode {
            DepthMode::Luminance => [value, value, value, 1.0],
            DepthMode::Intensity => [value; 4],
            DepthMode::Alpha => [0.0, 0.0, 0.0, value],
            DepthMode::Red => [value, 0.0, 0.0, 1.0],
        }
    }
}

/// The cube-map faces in GL's order (+x, -x, +y, -y, +z, -z).
pub const CUBE_FACES: usize = 6;

/// Two textures are the same when they sample the very same images the same way.
impl PartialEq for Texture {
    fn eq(&self, other: &Self) -> bool {
        self.one_dimensional == other.one_dimensional
            && self.per_face == other.per_face
            && self.sampler == other.sampler
            && self.depth == other.depth
            && self.anisotropy == other.anisotropy
            && self.slices == other.slices
            && self.levels.len() == other.levels.len()
            && self.levels.iter().zip(&other.levels).all(|(a, b)| Arc::ptr_eq(a, b))
    }
}

/// The texture coordinates of a 2x2 quad's top-left, bottom-left and bottom-right pixels
/// (after the division by q), from which softpipe takes a quad's level of detail.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuadCoords {
    pub s: [f32; 3],
    pub t: [f32; 3],
}

/// The coordinates (s, t, r) at the same three pixels of a quad: a cube map's direction, a 3D
/// texture's position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubeQuadCoords {
    pub s: [f32; 3],
    pub t: [f32; 3],
    pub r: [f32; 3],
}

impl Texture {
    /// `None` without a level, or with an empty base level.
    pub fn new(levels: Vec<Arc<Image>>, one_dimensional: bool, sampler: SamplerState) -> Option<Texture> {
        let base = levels.first()?;
        let per_face = levels.len();
        (base.width() > 0 && base.height() > 0).then_some(Texture { levels, per_face, one_dimensional, sampler, slices: Vec::new(), depth: None, anisotropy: None })
    }

    /// A 3D texture: level `l` of `levels` holds `slices[l]` slices one below the other.
    /// `None` without a level, or with a level that is empty or not a whole number of slices.
    pub fn new_volume(levels: Vec<Arc<Image>>, slices: Vec<usize>, sampler: SamplerState) -> Option<Texture> {
        let whole = levels.len() == slices.len() && levels.iter().zip(&slices).all(|(image, &n)| n > 0 && image.width() > 0 && image.height() > 0 && image.height() % n == 0);
        let texture = Texture::new(levels, false, sampler)?;
        whole.then_some(Texture { slices, ..texture })
    }

    /// Whether this is a 3D texture (sampled with [`Self::sample_volume`]).
    pub fn is_volume(&self) -> bool {
        !self.slices.is_empty()
    }

    /// A 3D texture quad's level of detail, as softpipe's `compute_lambda_3d`: the largest
    /// texel step of s, t and r across the quad.
    #[inline]
    pub fn volume_quad_lod(&self, quad: &CubeQuadCoords) -> f32 {
        let base = &self.levels[0];
        let steps = |c: [f32; 3]| max2((c[2] - c[1]).abs(), (c[0] - c[1]).abs());
        let (width, height, depth) = (base.width() as f32, (base.height() / self.slices[0]) as f32, self.slices[0] as f32);
        let rho = max2(max2(steps(quad.s) * width, steps(quad.t) * height), steps(quad.r) * depth);
        clamp(fast_log2(rho) + self.sampler.lod_bias, self.sampler.min_lod, self.sampler.max_lod)
    }

    /// A 3D texture's filtered colour at (s, t, r) for a quad of level of detail `lod` (from
    /// [`Self::volume_quad_lod`]), the levels selected as for 2D textures.
    #[inline]
    pub fn sample_volume(&self, s: f32, t: f32, r: f32, lod: f32) -> [f32; 4] {
        self.select_levels(0, self.per_face, lod, |filter, level| self.filter_volume(filter, level, s, t, r))
    }

    /// Level `level` of a 3D texture filtered at (s, t, r): its nearest texel, or the
    /// trilinear blend of the eight around (softpipe's `img_filter_3d_linear`, r last).
    fn filter_volume(&self, filter: Filter, level: usize, s: f32, t: f32, r: f32) -> [f32; 4] {
        let image = &self.levels[level];
        let slices = self.slices[level];
        let (width, height) = (image.width(), image.height() / slices);
        let texel = |x: i64, y: i64, z: i64| {
            let inside = y >= 0 && z >= 0 && y < height as i64 && z < slices as i64;
            if inside { Colour::texel(self, image, x, y + z * height as i64) } else { self.sampler.border }
        };
        let wrap = self.sampler.wrap;
        match filter {
            Filter::Nearest => texel(wrap_nearest(wrap[0], s, width), wrap_nearest(wrap[1], t, height), wrap_nearest(wrap[2], r, slices)),
            Filter::Linear => {
                let (x0, x1, a) = wrap_linear(wrap[0], s, width);
                let (y0, y1, b) = wrap_linear(wrap[1], t, height);
                let (z0, z1, c) = wrap_linear(wrap[2], r, slices);
                let plane = |z: i64| {
                    let texels = [texel(x0, y0, z), texel(x1, y0, z), texel(x0, y1, z), texel(x1, y1, z)];
                    std::array::from_fn::<f32, 4, _>(|k| lerp(b, lerp(a, texels[0][k], texels[1][k]), lerp(a, texels[2][k], texels[3][k])))
                };
                let (near, far) = (plane(z0), plane(z1));
                std::array::from_fn(|k| lerp(c, near[k], far[k]))
            }
        }
    }

    /// A cube map: `faces` holds the six faces' levels in GL's face order, the same number of
    /// square levels each. `None` when a face has no level or they differ in count.
    pub fn new_cube(faces: Vec<Vec<Arc<Image>>>, sampler: SamplerState) -> Option<Texture> {
        let per_face = faces.first()?.len();
        let complete = faces.len() == CUBE_FACES && per_face > 0 && faces.iter().all(|f| f.len() == per_face && f[0].width() > 0 && f[0].height() > 0);
        complete.then(|| Texture { levels: faces.into_iter().flatten().collect(), per_face, one_dimensional: false, sampler, slices: Vec::new(), depth: None, anisotropy: None })
    }

    /// This texture filtered anisotropically up to `max` (GL_TEXTURE_MAX_ANISOTROPY_EXT), as
    /// softpipe filters: only under a linear mipmap filter and above 1, else as before (3D
    /// textures and cube maps too, in the plane of s and t, measured).
    pub fn with_anisotropy(self, max: f32) -> Texture {
        let anisotropic = max > 1.0 && self.sampler.mip_filter == MipFilter::Linear;
        Texture { anisotropy: anisotropic.then_some(max), ..self }
    }

    pub fn is_anisotropic(&self) -> bool {
        self.anisotropy.is_some()
    }

    /// The anisotropic filter of softpipe's `mip_filter_linear_aniso` and `img_filter_2d_ewa`
    /// at (s, t) of a quad: the level from the minor axis of the footprint (the major one
    /// limited to `max` times it), then the texels of that level inside the ellipse of the
    /// quad's derivatives, weighted by exp(-2 r^2) from a 1024-entry table; nearest texels of
    /// the last level when the level reaches it.
    pub fn sample_anisotropic(&self, s: f32, t: f32, quad: &QuadCoords) -> [f32; 4] {
        self.anisotropic(s, t, quad, |level, s, t| self.filter::<Colour>(Filter::Nearest, level, s, t))
    }

    /// A 3D texture filtered anisotropically as softpipe filters it: the footprint and the
    /// ellipse in s and t alone, over the nearest texels of the slice r selects in each level.
    /// (softpipe reads each texel at the r of the quad's pixel whose place in its batch of
    /// four lookups the texel has, a slip glint does not copy: it reads at the pixel's own r.)
    pub fn sample_volume_anisotropic(&self, s: f32, t: f32, r: f32, quad: &QuadCoords) -> [f32; 4] {
        self.anisotropic(s, t, quad, |level, s, t| self.filter_volume(Filter::Nearest, level, s, t, r))
    }

    /// A cube map filtered anisotropically as softpipe filters it: each pixel of the quad on
    /// the face its own direction selects, the footprint from those face coordinates, the
    /// ellipse on the face of (s, t, r).
    pub fn sample_cube_anisotropic(&self, s: f32, t: f32, r: f32, quad: &CubeQuadCoords) -> [f32; 4] {
        self.cube_anisotropic::<Colour>(s, t, r, quad)
    }

    /// A depth texture's depth filtered anisotropically, then compared with `r` as
    /// [`Self::sample_depth`] compares (softpipe compares after any filter).
    pub fn sample_depth_anisotropic(&self, s: f32, t: f32, r: f32, quad: &QuadCoords) -> [f32; 4] {
        let Some(depth) = self.depth else { return self.sample_anisotropic(s, t, quad) };
        depth.finish(self.anisotropic(s, t, quad, |level, s, t| self.filter::<DepthTexels>(Filter::Nearest, level, s, t))[0], r)
    }

    /// A depth cube map's depth filtered anisotropically, then compared with `reference`.
    pub fn sample_cube_depth_anisotropic(&self, s: f32, t: f32, r: f32, reference: f32, quad: &CubeQuadCoords) -> [f32; 4] {
        let Some(depth) = self.depth else { return self.sample_cube_anisotropic(s, t, r, quad) };
        depth.finish(self.cube_anisotropic::<DepthTexels>(s, t, r, quad)[0], reference)
    }

    #[inline(always)]
    fn cube_anisotropic<T: Texels>(&self, s: f32, t: f32, r: f32, quad: &CubeQuadCoords) -> [f32; 4] {
        let (face, fs, ft) = cube_face(s, t, r);
        let corners = [0, 1, 2].map(|i| cube_face(quad.s[i], quad.t[i], quad.r[i]));
        let on_faces = QuadCoords { s: corners.map(|c| c.1), t: corners.map(|c| c.2) };
        let first = face * self.per_face;
        self.anisotropic(fs, ft, &on_faces, |level, s, t| self.filter::<T>(Filter::Nearest, first + level, s, t))
    }

    /// [`Self::sample_anisotropic`] with `nearest(level, s, t)` reading the nearest texel of
    /// a level (counted from the base level).
    #[inline(always)]
    fn anisotropic(&self, s: f32, t: f32, quad: &QuadCoords, nearest: impl Fn(usize, f32, f32) -> [f32; 4]) -> [f32; 4] {
        let max = self.anisotropy.unwrap_or(1.0);
        let (w0, h0) = self.level_size(0);
        let (w0, h0) = (w0 as f32, h0 as f32);
        let dudx = (quad.s[2] - quad.s[1]) * w0;
        let dudy = (quad.s[0] - quad.s[1]) * w0;
        let dvdx = (quad.t[2] - quad.t[1]) * h0;
        let dvdy = (quad.t[0] - quad.t[1]) * h0;
        let px2 = dudx * dudx + dvdx * dvdx;
        let py2 = dudy * dudy + dvdy * dvdy;
        let (pmax2, mut pmin2) = if px2 < py2 { (py2, px2) } else { (px2, py2) };
        if pmax2 / pmin2 > max * max {
            pmin2 = pmax2 / (max * max);
        }
        let lambda = 0.5 * fast_log2(pmin2) + self.sampler.lod_bias;
        let lod = clamp(lambda, self.sampler.min_lod, self.sampler.max_lod);
        let last = self.per_face - 1;
        let level = if lod > 0.0 { lod as usize } else { 0 };
        if level >= last {
            return nearest(last, s, t);
        }
        self.ewa(level, s, t, [dudx, dvdx, dudy, dvdy], nearest)
    }

    /// The width and height of level `level` (of one slice of a 3D texture, of one face of a
    /// cube map).
    fn level_size(&self, level: usize) -> (usize, usize) {
        let image = &self.levels[level];
        let slices = self.slices.get(level).copied().unwrap_or(1).max(1);
        (image.width(), image.height() / slices)
    }

    /// softpipe's `img_filter_2d_ewa` on level `level` for one pixel; `d` holds du/dx, dv/dx,
    /// du/dy, dv/dy in base-level texels. The ellipse's bounding box is limited to
    /// [`EWA_MAX_SPAN`] texels a side, which only a degenerate footprint (NaN, infinite or
    /// beyond the anisotropy limit's reach) meets.
    #[inline(always)]
    fn ewa(&self, level: usize, s: f32, t: f32, d: [f32; 4], nearest: impl Fn(usize, f32, f32) -> [f32; 4]) -> [f32; 4] {
        let (width, height) = self.level_size(level);
        let (width, height) = (width as f32, height as f32);
        let (base_width, base_height) = self.level_size(0);
        let scaling = 1.0 / (1u64 << level.min(63)) as f32;
        let [ux, vx, uy, vy] = d.map(|v| v * scaling);
        let mut a = vx * vx + vy * vy + 1.0;
        let mut b = -2.0 * (ux * vx + uy * vy);
        let mut c = ux * ux + uy * uy + 1.0;
        let f = a * c - b * b / 4.0;
        let det = -b * b + 4.0 * c * a;
        let box_u = 2.0 / det * (det * c * f).sqrt();
        let box_v = 2.0 / det * (a * det * f).sqrt();
        let form_scale = (EWA_TABLE.len() - 1) as f64 / f as f64;
        a = (a as f64 * form_scale) as f32;
        b = (b as f64 * form_scale) as f32;
        c = (c as f64 * form_scale) as f32;
        let ddq = 2.0 * a;
        let tex_u = -0.5 + s * base_width as f32 * scaling;
        let tex_v = -0.5 + t * base_height as f32 * scaling;
        let span = |lo: f32, hi: f32| {
            let (lo, hi) = (lo.floor(), hi.ceil());
            let sane = lo.is_finite() && hi.is_finite() && hi - lo <= EWA_MAX_SPAN;
            sane.then(|| (lo as i64, hi as i64))
        };
        let (Some((u0, u1)), Some((v0, v1))) = (span(tex_u - box_u, tex_u + box_u), span(tex_v - box_v, tex_v + box_v)) else {
            return nearest(level, s, t);
        };
        let big_u = u0 as f32 - tex_u;
        let (mut num, mut den) = ([0.0f32; 4], 0.0f32);
        for v in v0..=v1 {
            let big_v = v as f32 - tex_v;
            let mut dq = a * (2.0 * big_u + 1.0) + b * big_v;
            let mut q = (c * big_v + b * big_u) * big_v + a * big_u * big_u;
            for u in u0..=u1 {
                if q < EWA_TABLE.len() as f32 {
                    let weight = ewa_weight(if q >= 0.0 { q as usize } else { 0 });
                    let texel = nearest(level, (u as f32 + 0.5) / width, (v as f32 + 0.5) / height);
                    (0..4).for_each(|k| num[k] += weight * texel[k]);
                    den += weight;
                }
                q += dq;
                dq += ddq;
            }
        }
        if den <= 0.0 {
            return nearest(level, s, t);
        }
        num.map(|n| n / den)
    }

    /// This texture as a depth texture: its texels hold depths, read as `depth` says.
    pub fn with_depth(self, depth: DepthSampling) -> Texture {
        Texture { depth: Some(depth), ..self }
    }

    /// Whether this is a cube map (sampled with [`Self::sample_cube`]).
    pub fn is_cube(&self) -> bool {
        self.per_face < self.levels.len()
    }

    /// A cube map quad's level of detail, as softpipe's `compute_lambda_cube`: the largest step
    /// of the direction coordinates themselves (not of the face coordinates), times half the
    /// face's width.
    #[inline]
    pub fn cube_quad_lod(&self, quad: &CubeQuadCoords) -> f32 {
        let steps = |c: [f32; 3]| max2((c[2] - c[1]).abs(), (c[0] - c[1]).abs());
        let rho = max2(max2(steps(quad.s), steps(quad.t)), steps(quad.r)) * self.levels[0].width() as f32 / 2.0;
        clamp(fast_log2(rho) + self.sampler.lod_bias, self.sampler.min_lod, self.sampler.max_lod)
    }

    /// A cube map's filtered colour in direction (s, t, r): the face of the major axis (GL 1.3
    /// table 3.19, a tie going to x, then y, as softpipe's `convert_cube` breaks it), sampled
    /// at ((sc / |ma| + 1) / 2, (tc / |ma| + 1) / 2) with the sampler's wraps.
    #[inline]
    pub fn sample_cube(&self, s: f32, t: f32, r: f32, lod: f32) -> [f32; 4] {
        let (face, fs, ft) = cube_face(s, t, r);
        self.sample_levels::<Colour>(face * self.per_face, self.per_face, fs, ft, lod)
    }

    /// The level of detail of a quad, as softpipe's `compute_lambda_2d` (1D: s alone) has it:
    /// log2 of the largest texel step across the quad, biased and clamped to the LOD range.
    #[inline]
    pub fn quad_lod(&self, quad: &QuadCoords) -> f32 {
        let base = &self.levels[0];
        // Top-left, bottom-left, bottom-right: d/dx is BR - BL, d/dy TL - BL.
        let steps = |c: [f32; 3]| max2((c[2] - c[1]).abs(), (c[0] - c[1]).abs());
        let along_s = steps(quad.s) * base.width() as f32;
        let rho = if self.one_dimensional { along_s } else { max2(along_s, steps(quad.t) * base.height() as f32) };
        let lambda = fast_log2(rho) + self.sampler.lod_bias;
        clamp(lambda, self.sampler.min_lod, self.sampler.max_lod)
    }

    /// The filtered colour at (s, t) for a quad of level of detail `lod` (from
    /// [`Self::quad_lod`]): the magnification filter at or below 0, else the minification
    /// filter on the level or levels the mipmap filter selects.
    #[inline]
    pub fn sample(&self, s: f32, t: f32, lod: f32) -> [f32; 4] {
        self.sample_levels::<Colour>(0, self.per_face, s, t, lod)
    }

    /// Whether this is a depth texture (sampled with [`Self::sample_depth`]).
    pub fn is_depth(&self) -> bool {
        self.depth.is_some()
    }

    /// A depth texture's colour at (s, t) with reference `r` (r/q): the depth filtered as
    /// colours are, then, as softpipe's `sample_compare` does after filtering, compared with
    /// `r` clamped to [0, 1] (1 when the comparison passes, else 0), or the depth itself
    /// without a comparison; spread by GL_DEPTH_TEXTURE_MODE.
    #[inline]
    pub fn sample_depth(&self, s: f32, t: f32, r: f32, lod: f32) -> [f32; 4] {
        let Some(depth) = self.depth else { return self.sample(s, t, lod) };
        depth.finish(self.sample_levels::<DepthTexels>(0, self.per_face, s, t, lod)[0], r)
    }

    /// A depth cube map's colour in direction (s, t, r), the face chosen as
    /// [`Self::sample_cube`] chooses it, its depth compared with `reference` as
    /// [`Self::sample_depth`] compares.
    #[inline]
    pub fn sample_cube_depth(&self, s: f32, t: f32, r: f32, reference: f32, lod: f32) -> [f32; 4] {
        let Some(depth) = self.depth else { return self.sample_cube(s, t, r, lod) };
        let (face, fs, ft) = cube_face(s, t, r);
        depth.finish(self.sample_levels::<DepthTexels>(face * self.per_face, self.per_face, fs, ft, lod)[0], reference)
    }

    /// [`Self::sample`] on the `count` levels from `levels[first]` on (one cube face's), their
    /// texels read by `T`.
    #[inline(always)]
    fn sample_levels<T: Texels>(&self, first: usize, count: usize, s: f32, t: f32, lod: f32) -> [f32; 4] {
        self.select_levels(first, count, lod, |filter, level| self.filter::<T>(filter, level, s, t))
    }

    /// The colour of a quad of level of detail `lod` on the `count` levels from
    /// `levels[first]` on: `filtered(filter, level)` of the magnification filter at or below
    /// 0, else of the minification filter on the level or levels the mipmap filter selects.
    #[inline(always)]
    fn select_levels(&self, first: usize, count: usize, lod: f32, filtered: impl Fn(Filter, usize) -> [f32; 4]) -> [f32; 4] {
        let sampler = &self.sampler;
        let last = first + count - 1;
        if lod <= 0.0 || lod.is_nan() {
            return filtered(sampler.mag_filter, first);
        }
        match sampler.mip_filter {
            MipFilter::None => filtered(sampler.min_filter, first),
            MipFilter::Nearest => filtered(sampler.min_filter, first.saturating_add((lod + 0.5) as usize).min(last)),
            MipFilter::Linear => {
                let level = first.saturating_add(lod as usize);
                if level >= last {
                    return filtered(sampler.min_filter, last);
                }
                let blend = frac(lod);
                let (near, far) = (filtered(sampler.min_filter, level), filtered(sampler.min_filter, level + 1));
                std::array::from_fn(|c| lerp(blend, near[c], far[c]))
            }
        }
    }

    fn filter<T: Texels>(&self, filter: Filter, level: usize, s: f32, t: f32) -> [f32; 4] {
        let image = &self.levels[level];
        match filter {
            Filter::Nearest => {
                let x = wrap_nearest(self.sampler.wrap[0], s, image.width());
                let y = if self.one_dimensional { 0 } else { wrap_nearest(self.sampler.wrap[1], t, image.height()) };
                T::texel(self, image, x, y)
            }
            Filter::Linear => {
                let (x0, x1, a) = wrap_linear(self.sampler.wrap[0], s, image.width());
                if self.one_dimensional {
                    let (left, right) = (T::texel(self, image, x0, 0), T::texel(self, image, x1, 0));
                    return std::array::from_fn(|c| lerp(a, left[c], right[c]));
                }
                let (y0, y1, b) = wrap_linear(self.sampler.wrap[1], t, image.height());
                let texels = [T::texel(self, image, x0, y0), T::texel(self, image, x1, y0), T::texel(self, image, x0, y1), T::texel(self, image, x1, y1)];
                std::array::from_fn(|c| lerp(b, lerp(a, texels[0][c], texels[1][c]), lerp(a, texels[2][c], texels[3][c])))
            }
        }
    }
}

/// How a texture's stored texels read as floats.
trait Texels {
    /// The texel at (x, y) of `image`, or the border colour outside the image.
    fn texel(texture: &Texture, image: &Image, x: i64, y: i64) -> [f32; 4];
}

/// Colour texels: 8-bit channels.
struct Colour;

impl Texels for Colour {
    #[inline(always)]
    fn texel(texture: &Texture, image: &Image, x: i64, y: i64) -> [f32; 4] {
        if x < 0 || y < 0 {
            return texture.sampler.border;
        }
        match image.texel(x as usize, y as usize) {
            Some(texel) => texel.map(|b| b as f32 * (1.0 / 255.0)),
            None => texture.sampler.border,
        }
    }
}

/// Depth texels: an unsigned normalized depth of [`DepthSampling::max`] in each texel's four
/// bytes (little-endian), read in every channel.
struct DepthTexels;

impl Texels for DepthTexels {
    #[inline(always)]
    fn texel(texture: &Texture, image: &Image, x: i64, y: i64) -> [f32; 4] {
        let max = texture.depth.map_or(u32::MAX, |d| d.max);
        match (x >= 0 && y >= 0).then(|| image.texel(x as usize, y as usize)).flatten() {
            Some(texel) => [(u32::from_le_bytes(texel) as f64 / max as f64) as f32; 4],
            None => texture.sampler.border,
        }
    }
}

/// The face a direction selects and the face's (s, t), as softpipe's `convert_cube` computes
/// them. A zero or NaN direction gives +z at NaN coordinates, which the wraps keep in range.
#[inline]
fn cube_face(rx: f32, ry: f32, rz: f32) -> (usize, f32, f32) {
    let (ax, ay, az) = (rx.abs(), ry.abs(), rz.abs());
    if ax >= ay && ax >= az {
        let ima = -0.5 / ax;
        let sign = if rx >= 0.0 { 1.0 } else { -1.0 };
        (if rx >= 0.0 { 0 } else { 1 }, sign * rz * ima + 0.5, ry * ima + 0.5)
    } else if ay >= ax && ay >= az {
        let ima = -0.5 / ay;
        let sign = if ry >= 0.0 { 1.0 } else { -1.0 };
        (if ry >= 0.0 { 2 } else { 3 }, -rx * ima + 0.5, sign * -rz * ima + 0.5)
    } else {
        let ima = -0.5 / az;
        let sign = if rz >= 0.0 { 1.0 } else { -1.0 };
        (if rz >= 0.0 { 4 } else { 5 }, sign * -rx * ima + 0.5, ry * ima + 0.5)
    }
}

/// The texel index of `s` for nearest filtering in an image `size` texels wide: in
/// [0, size), or -1 or `size` for the border (clamp to border).
fn wrap_nearest(wrap: Wrap, s: f32, size: usize) -> i64 {
    let n = size as f32;
    let last = size as i64 - 1;
    match wrap {
        Wrap::Repeat => floor(s * n).rem_euclid(size as i64),
        Wrap::Clamp => {
            let u = s * n;
            if u <= 0.0 { 0 } else if u >= n { last } else { floor(u) }
        }
        Wrap::ClampToEdge => {
            let u = s * n;
            if u < 0.5 { 0 } else if u > n - 0.5 { last } else { floor(u) }
        }
        Wrap::ClampToBorder => {
            let u = s * n;
            if u <= -0.5 { -1 } else if u >= n + 0.5 { size as i64 } else { floor(u) }
        }
        Wrap::MirroredRepeat => {
            let u = mirrored(s);
            let min = 1.0 / (2.0 * n);
            if u < min { 0 } else if u > 1.0 - min { last } else { floor(u * n).clamp(0, last) }
        }
    }
    // A NaN coordinate floors to 0 (`as` saturates), which every arm keeps in range.
}

/// The two texel indices and the weight of the second for linear filtering of `s` in an image
/// `size` texels wide; an index of -1 or `size` is the border.
fn wrap_linear(wrap: Wrap, s: f32, size: usize) -> (i64, i64, f32) {
    let n = size as f32;
    let last = size as i64 - 1;
    match wrap {
        Wrap::Repeat => {
            let u = s * n - 0.5;
            let i0 = floor(u).rem_euclid(size as i64);
            (i0, (i0 + 1).rem_euclid(size as i64), frac(u))
        }
        Wrap::Clamp => {
            let u = clamp(s * n, 0.0, n) - 0.5;
            let i0 = floor(u);
            (i0, i0 + 1, frac(u))
        }
        Wrap::ClampToEdge => {
            let u = clamp(s * n, 0.0, n) - 0.5;
            let i0 = floor(u);
            (i0.max(0), (i0 + 1).min(last), frac(u))
        }
        Wrap::ClampToBorder => {
            let u = clamp(s * n, -1.0, n + 0.5) - 0.5;
            let i0 = floor(u);
            (i0, i0 + 1, frac(u))
        }
        Wrap::MirroredRepeat => {
            // softpipe's `wrap_linear_mirror_repeat`: the mirrored copies run backwards.
            let forward = floor_f(s) as i64 & 1 == 0;
            let f = frac(s);
            let u = if forward { f * n - 0.5 } else { (1.0 - f) * n + 0.5 };
            let i0 = floor(u);
            let i1 = if forward { i0 + 1 } else { i0 - 1 };
            let fold = |i: i64| if i < 0 { 1 + i } else { i }.clamp(0, last);
            let weight = if forward { frac(u) } else { frac(1.0 - u) };
            (fold(i0), fold(i1), weight)
        }
    }
}

/// `s` folded into [0, 1] by mirroring every other repeat.
fn mirrored(s: f32) -> f32 {
    let f = frac(s);
    if floor_f(s) as i64 & 1 == 1 { 1.0 - f } else { f }
}

/// The fractional part, `f - floor(f)` (NaN and infinities give NaN, which callers clamp).
#[inline]
fn frac(f: f32) -> f32 {
    f - floor_f(f)
}

#[inline]
fn floor_f(f: f32) -> f32 {
    f.floor()
}

/// floor(f) as an integer, saturating (NaN gives 0).
#[inline]
fn floor(f: f32) -> i64 {
    f.floor() as i64
}

#[inline]
fn lerp(a: f32, v0: f32, v1: f32) -> f32 {
    v0 + a * (v1 - v0)
}

/// C's MAX2: the second operand when the first is not greater (so NaN first gives the second).
#[inline]
fn max2(a: f32, b: f32) -> f32 {
    if a > b { a } else { b }
}

/// C's CLAMP: NaN passes through.
#[inline]
fn clamp(x: f32, lo: f32, hi: f32) -> f32 {
    if x < lo { lo } else if x > hi { hi } else { x }
}

/// The bits of the mantissa that index Mesa's table of log2(1 + m) (`util_fast_log2`): 8 in
/// Mesa 22.3, measured (a receding plane's mipmap levels flip along whole quad rows with 16).
const LOG2_TABLE_BITS: u32 = 8;

/// Mesa's `util_fast_log2`: the exponent plus log2 of the mantissa rounded to 1/256, the
/// table entry computed in double precision and rounded to float. Finite for every input (0
/// gives -127, infinity and NaN 128 and up).
#[inline]
pub fn fast_log2(x: f32) -> f32 {
    let bits = x.to_bits();
    let exponent = ((bits & 0x7f80_0000) >> 23) as i32 - 127;
    let index = ((bits & 0x007f_ffff) + (1 << (22 - LOG2_TABLE_BITS))) >> (23 - LOG2_TABLE_BITS);
    let mantissa = (1.0 + index as f64 * (1.0 / (1u64 << LOG2_TABLE_BITS) as f64)).log2() as f32;
    exponent as f32 + mantissa
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checker(size: usize) -> Arc<Image> {
        Arc::new(Image::new(size, size, (0..size * size).map(|i| if (i % size + i / size) % 2 == 0 { [255; 4] } else { [0, 0, 0, 255] }).collect()))
    }

    fn sampler(min: Filter, mip: MipFilter, mag: Filter, wrap: Wrap) -> SamplerState {
        SamplerState { min_filter: min, mip_filter: mip, mag_filter: mag, wrap: [wrap; 3], border: [0.0, 0.0, 1.0, 1.0], lod_bias: 0.0, min_lod: -1000.0, max_lod: 1000.0 }
    }

    #[test]
    fn fast_log2_is_exact_on_powers_of_two_and_finite_everywhere() {
        for e in -20..20 {
            assert_eq!(fast_log2(2f32.powi(e)), e as f32);
        }
        assert!((fast_log2(3.0) - 3f32.log2()).abs() < 1e-4);
        for x in [0.0, -0.0, f32::INFINITY, f32::NAN, f32::MIN_POSITIVE / 4.0, 1e30] {
            assert!(fast_log2(x).is_finite(), "{x}");
        }
    }

    /// No coordinate and no level of detail reads outside the images, whatever the wrap and
    /// filter (Image::texel would return None, and the border would show; the indexing itself
    /// is what must not fail).
    #[test]
    fn hostile_coordinates_stay_inside_the_images() {
        let levels = vec![checker(4), checker(2), checker(1)];
        let values = [f32::NAN, f32::INFINITY, -f32::INFINITY, 1e30, -1e30, 0.0, 1.0, -0.5, 0.999_999, 7.25, -3.75];
        for wrap in [Wrap::Repeat, Wrap::Clamp, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirroredRepeat] {
            for (min, mip) in [(Filter::Nearest, MipFilter::None), (Filter::Linear, MipFilter::Linear), (Filter::Nearest, MipFilter::Nearest)] {
                for one_dimensional in [false, true] {
                    let texture = Texture::new(levels.clone(), one_dimensional, sampler(min, mip, Filter::Linear, wrap)).unwrap();
                    for &s in &values {
                        for &t in &values {
                            let quad = QuadCoords { s: [s, t, s], t: [t, s, t] };
                            for lod in [texture.quad_lod(&quad), f32::NAN, 1e30, -1e30, 0.5, 1.5, 9.0] {
                                let _ = texture.sample(s, t, lod);
                            }
                        }
                    }
                }
            }
        }
    }

    /// Cube maps, depth textures and the anisotropic filter under the same hostile values:
    /// every read stays inside the images and the anisotropic filter's scan stays bounded.
    #[test]
    fn hostile_coordinates_stay_inside_cube_depth_and_anisotropic_textures() {
        let chain = || vec![checker(4), checker(2), checker(1)];
        let values = [f32::NAN, f32::INFINITY, -f32::INFINITY, 1e30, -1e30, 0.0, 1.0, -0.5, 7.25];
        let sampled = sampler(Filter::Linear, MipFilter::Linear, Filter::Linear, Wrap::Repeat);
        let cube = Texture::new_cube((0..CUBE_FACES).map(|_| chain()).collect(), sampled).unwrap();
        let depth = Texture::new(chain(), false, sampled).unwrap().with_depth(DepthSampling { compare: Some(DepthFunc::LessEqual), mode: DepthMode::Intensity, max: 0xFF_FFFF });
        let anisotropic = Texture::new(chain(), false, sampled).unwrap().with_anisotropy(16.0);
        let depth_cube = cube.clone().with_anisotropy(4.0).with_depth(DepthSampling { compare: Some(DepthFunc::Less), mode: DepthMode::Luminance, max: 0xFFFF });
        let anisotropic_depth = depth.clone().with_anisotropy(8.0);
        let anisotropic_cube = cube.clone().with_anisotropy(16.0);
        let anisotropic_volume = volume(&[4, 2, 1], Wrap::Repeat, Filter::Linear, MipFilter::Linear).with_anisotropy(16.0);
        assert!(cube.is_cube() && depth.is_depth() && anisotropic.is_anisotropic() && anisotropic_cube.is_anisotropic() && anisotropic_volume.is_anisotropic());
        for &s in &values {
            for &t in &values {
                for &r in &values {
                    let quad = CubeQuadCoords { s: [s, t, r], t: [t, r, s], r: [r, s, t] };
                    let _ = cube.sample_cube(s, t, r, cube.cube_quad_lod(&quad));
                    let flat = QuadCoords { s: [s, t, r], t: [r, s, t] };
                    let _ = depth.sample_depth(s, t, r, depth.quad_lod(&flat));
                    let _ = anisotropic.sample_anisotropic(s, t, &flat);
                    let _ = depth_cube.sample_cube_depth(s, t, r, s, depth_cube.cube_quad_lod(&quad));
                    let _ = depth_cube.sample_cube_depth_anisotropic(s, t, r, s, &quad);
                    let _ = anisotropic_depth.sample_depth_anisotropic(s, t, r, &flat);
                    let _ = anisotropic_cube.sample_cube_anisotropic(s, t, r, &quad);
                    let _ = anisotropic_volume.sample_volume_anisotropic(s, t, r, &flat);
                }
            }
        }
    }

    /// A 3D texture's levels of `size`^3 texels, slice z of each a checker of value 255 - z.
    fn volume(sizes: &[usize], wrap: Wrap, min: Filter, mip: MipFilter) -> Texture {
        let level = |n: usize| Arc::new(Image::new(n, n * n, (0..n * n * n).map(|i| [(255 - i / (n * n)) as u8, ((i % n + i / n) % 2 * 255) as u8, 0, 255]).collect()));
        Texture::new_volume(sizes.iter().map(|&n| level(n)).collect(), sizes.to_vec(), sampler(min, mip, Filter::Linear, wrap)).unwrap()
    }

    #[test]
    fn hostile_coordinates_stay_inside_3d_textures() {
        let values = [f32::NAN, f32::INFINITY, -f32::INFINITY, 1e30, -1e30, 0.0, 1.0, -0.5, 0.999_999, 7.25];
        for wrap in [Wrap::Repeat, Wrap::Clamp, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirroredRepeat] {
            for (min, mip) in [(Filter::Nearest, MipFilter::None), (Filter::Linear, MipFilter::Linear), (Filter::Nearest, MipFilter::Nearest)] {
                let texture = volume(&[4, 2, 1], wrap, min, mip);
                for &s in &values {
                    for &t in &values {
                        for &r in &values {
                            let quad = CubeQuadCoords { s: [s, t, r], t: [t, r, s], r: [r, s, t] };
                            for lod in [texture.volume_quad_lod(&quad), f32::NAN, 1e30, -1e30, 0.5, 1.5, 9.0] {
                                let _ = texture.sample_volume(s, t, r, lod);
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn slices_are_chosen_by_r_and_blended_between() {
        let nearest = volume(&[4], Wrap::ClampToEdge, Filter::Nearest, MipFilter::None);
        let near_slice = |r: f32| (nearest.sample_volume(0.1, 0.1, r, 1.0)[0] * 255.0).round();
        assert_eq!([0.1, 0.3, 0.6, 0.9].map(near_slice), [255.0, 254.0, 253.0, 252.0]);
        let linear = volume(&[4], Wrap::ClampToEdge, Filter::Linear, MipFilter::None);
        // r = 0.5 is halfway between slices 1 and 2; (s, t) at a texel centre reads one texel.
        let texel = linear.sample_volume(0.125, 0.125, 0.5, 1.0);
        assert!((texel[0] * 255.0 - 253.5).abs() < 1e-3, "{texel:?}");
        // The level of detail takes the largest step, r's among them.
        let quad = CubeQuadCoords { s: [0.0; 3], t: [0.0; 3], r: [0.5, 0.0, 0.0] };
        assert_eq!(linear.volume_quad_lod(&quad), 1.0, "half the volume's 4 slices a pixel: 2 texels");
        let mipmapped = volume(&[4, 2, 1], Wrap::Repeat, Filter::Linear, MipFilter::Linear);
        assert!(!nearest.is_cube() && nearest.is_volume() && mipmapped.with_anisotropy(16.0).is_anisotropic(), "3D textures filter anisotropically too");
    }

    /// A depth cube map compares the depth of the face the direction selects.
    #[test]
    fn a_depth_cube_map_compares_on_the_selected_face() {
        let face = |depth: u8| vec![Arc::new(Image::new(2, 2, vec![[depth, 0, 0, 0]; 4]))];
        let faces = (0..CUBE_FACES).map(|f| face(40 * f as u8 + 10)).collect();
        let sampled = sampler(Filter::Nearest, MipFilter::None, Filter::Nearest, Wrap::ClampToEdge);
        let depth = DepthSampling { compare: Some(DepthFunc::GreaterEqual), mode: DepthMode::Intensity, max: 255 };
        let cube = Texture::new_cube(faces, sampled).unwrap().with_depth(depth);
        // -y holds 130/255 (0.51): GL_GEQUAL passes for 0.52, not for 0.5; +x holds 10/255.
        assert_eq!(cube.sample_cube_depth(0.1, -1.0, 0.2, 0.52, 0.0), [1.0; 4]);
        assert_eq!(cube.sample_cube_depth(0.1, -1.0, 0.2, 0.5, 0.0), [0.0; 4]);
        assert_eq!(cube.sample_cube_depth(1.0, 0.1, 0.2, 0.04, 0.0), [1.0; 4]);
        assert_eq!(cube.sample_cube_depth(1.0, 0.1, 0.2, 0.03, 0.0), [0.0; 4]);
    }

    #[test]
    fn cube_faces_are_chosen_by_the_major_axis() {
        assert_eq!(cube_face(1.0, 0.2, -0.3).0, 0);
        assert_eq!(cube_face(-1.0, 0.2, -0.3).0, 1);
        assert_eq!(cube_face(0.1, 2.0, -0.3).0, 2);
        assert_eq!(cube_face(0.1, -2.0, -0.3).0, 3);
        assert_eq!(cube_face(0.1, 0.2, 3.0).0, 4);
        assert_eq!(cube_face(0.1, 0.2, -3.0).0, 5);
        // +x: s runs along -z, t along -y (GL 1.3 table 3.19).
        assert_eq!(cube_face(1.0, -1.0, -1.0), (0, 1.0, 1.0));
    }

    #[test]
    fn repeat_and_clamp_pick_the_texels_softpipe_picks() {
        let texture = Texture::new(vec![checker(4)], false, sampler(Filter::Nearest, MipFilter::None, Filter::Nearest, Wrap::Repeat)).unwrap();
        assert_eq!(texture.sample(0.1, 0.1, 0.0), [1.0; 4]);
        assert_eq!(texture.sample(1.1, -0.9, 0.0), [1.0; 4]);
        assert_eq!(texture.sample(0.3, 0.1, 0.0), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(wrap_nearest(Wrap::ClampToBorder, -0.2, 4), -1);
        assert_eq!(wrap_nearest(Wrap::ClampToBorder, 1.2, 4), 4);
        assert_eq!(wrap_linear(Wrap::Clamp, -1.0, 4), (-1, 0, 0.5));
        assert_eq!(wrap_linear(Wrap::ClampToEdge, 1.0, 4), (3, 3, 0.5));
        // The border colour (blue) blends in at the edge under GL_CLAMP: three of the four
        // texels at the corner are border, one the white texel (0, 0).
        let clamped = Texture::new(vec![checker(4)], false, sampler(Filter::Linear, MipFilter::None, Filter::Linear, Wrap::Clamp)).unwrap();
        assert_eq!(clamped.sample(0.0, 0.0, 0.0), [0.25, 0.25, 1.0, 1.0]);
    }

    #[test]
    fn the_quad_lod_selects_levels_as_softpipe_does() {
        let levels = vec![checker(8), Arc::new(Image::new(4, 4, vec![[10; 4]; 16])), Arc::new(Image::new(2, 2, vec![[20; 4]; 4])), Arc::new(Image::new(1, 1, vec![[30; 4]]))];
        let texture = Texture::new(levels, false, sampler(Filter::Nearest, MipFilter::Nearest, Filter::Nearest, Wrap::Repeat)).unwrap();
        // Steps of a quarter of the texture across the quad: 2 texels, lod 1.
        let quad = QuadCoords { s: [0.0, 0.0, 0.25], t: [0.0, 0.0, 0.0] };
        assert_eq!(texture.quad_lod(&quad), 1.0);
        // Texels read as softpipe reads them, b * (1 / 255).
        let texel = |b: f32| [b * (1.0 / 255.0); 4];
        assert_eq!(texture.sample(0.3, 0.3, 1.0), texel(10.0));
        assert_eq!(texture.sample(0.3, 0.3, 1.6), texel(20.0));
        assert_eq!(texture.sample(0.3, 0.3, 40.0), texel(30.0));
    }
}
