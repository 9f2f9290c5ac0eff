//! Texture sampling, as softpipe samples (Mesa's `sp_tex_sample.c`): the level of detail of a
//! 2x2 quad from its texture coordinates' differences, the mipmap level or levels it selects,
//! the wrap of each coordinate to texel indices, and nearest or bilinear filtering of 8-bit
//! texels read as floats (`b * (1 / 255)`, as softpipe's tile cache converts them).
//!
//! Whatever the coordinates (NaN, infinity, 1e30) or the level of detail, every texel index is
//! clamped into its image or names the border colour: an image is never read out of bounds.

use super::resources::Image;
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
    /// The wrap of s and of t.
    pub wrap: [Wrap; 2],
    pub border: [f32; 4],
    /// Added to every quad's level of detail (the texture's and the unit's together).
    pub lod_bias: f32,
    pub min_lod: f32,
    pub max_lod: f32,
}

/// A texture's images, the base level first, and how they are sampled.
#[derive(Clone, Debug)]
pub struct Texture {
    /// The base level and the levels after it that the mipmap filters may select (at least one).
    levels: Vec<Arc<Image>>,
    /// A 1D texture reads row 0 alone: t neither wraps nor selects.
    one_dimensional: bool,
    sampler: SamplerState,
}

/// Two textures are the same when they sample the very same images the same way.
impl PartialEq for Texture {
    fn eq(&self, other: &Self) -> bool {
        self.one_dimensional == other.one_dimensional
            && self.sampler == other.sampler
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

impl Texture {
    /// `None` without a level, or with an empty base level.
    pub fn new(levels: Vec<Arc<Image>>, one_dimensional: bool, sampler: SamplerState) -> Option<Texture> {
        let base = levels.first()?;
        (base.width() > 0 && base.height() > 0).then_some(Texture { levels, one_dimensional, sampler })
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
        let sampler = &self.sampler;
        let last = self.levels.len() - 1;
        if lod <= 0.0 || lod.is_nan() {
            return self.filter(sampler.mag_filter, 0, s, t);
        }
        match sampler.mip_filter {
            MipFilter::None => self.filter(sampler.min_filter, 0, s, t),
            MipFilter::Nearest => self.filter(sampler.min_filter, ((lod + 0.5) as usize).min(last), s, t),
            MipFilter::Linear => {
                let level = lod as usize;
                if level >= last {
                    return self.filter(sampler.min_filter, last, s, t);
                }
                let blend = frac(lod);
                let (near, far) = (self.filter(sampler.min_filter, level, s, t), self.filter(sampler.min_filter, level + 1, s, t));
                std::array::from_fn(|c| lerp(blend, near[c], far[c]))
            }
        }
    }

    fn filter(&self, filter: Filter, level: usize, s: f32, t: f32) -> [f32; 4] {
        let image = &self.levels[level];
        match filter {
            Filter::Nearest => {
                let x = wrap_nearest(self.sampler.wrap[0], s, image.width());
                let y = if self.one_dimensional { 0 } else { wrap_nearest(self.sampler.wrap[1], t, image.height()) };
                self.texel(image, x, y)
            }
            Filter::Linear => {
                let (x0, x1, a) = wrap_linear(self.sampler.wrap[0], s, image.width());
                if self.one_dimensional {
                    let (left, right) = (self.texel(image, x0, 0), self.texel(image, x1, 0));
                    return std::array::from_fn(|c| lerp(a, left[c], right[c]));
                }
                let (y0, y1, b) = wrap_linear(self.sampler.wrap[1], t, image.height());
                let texels = [self.texel(image, x0, y0), self.texel(image, x1, y0), self.texel(image, x0, y1), self.texel(image, x1, y1)];
                std::array::from_fn(|c| lerp(b, lerp(a, texels[0][c], texels[1][c]), lerp(a, texels[2][c], texels[3][c])))
            }
        }
    }

    /// The texel at (x, y) of `image` as floats, or the border colour outside the image.
    #[inline]
    fn texel(&self, image: &Image, x: i64, y: i64) -> [f32; 4] {
        if x < 0 || y < 0 {
            return self.sampler.border;
        }
        match image.texel(x as usize, y as usize) {
            Some(texel) => texel.map(|b| b as f32 * (1.0 / 255.0)),
            None => self.sampler.border,
        }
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
        SamplerState { min_filter: min, mip_filter: mip, mag_filter: mag, wrap: [wrap; 2], border: [0.0, 0.0, 1.0, 1.0], lod_bias: 0.0, min_lod: -1000.0, max_lod: 1000.0 }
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
