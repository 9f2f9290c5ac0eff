//! GL_GENERATE_MIPMAP (GL 1.4): a change of a texture's base level remakes every level after
//! it, down to 1x1 (1x1x1 for 3D textures) or GL_TEXTURE_MAX_LEVEL, with the base level's
//! internal format; for every target, a cube map face by face, and for depth textures too.
//!
//! Mesa's state tracker generates the levels on softpipe by blitting each level into the next
//! with linear filtering: every texel of a level is the previous level bilinearly (3D:
//! trilinearly) sampled at the texel's centre, clamped to the edge, in softpipe's float
//! arithmetic, and rounded to 8 bits (measured: a 2x2 average of 148.5 gives 149 and one of
//! 90.5 gives 90, as that float arithmetic does; a 5-texel row halves to the texels at 1.25 and
//! 3.75, not to box sums; a 3D level is no box filter of 2x2x2 either, as Mesa's software
//! `_mesa_generate_mipmap` would make it: 5x3x3 halves to the samples at (1.25, 1.5, 1.5) and
//! (3.75, 1.5, 1.5)). A depth level's samples are depths in float, truncated to the level's
//! bits as Mesa packs depths (measured: 16-bit 31726.75 gives 31726).
//! glint samples with its own sampler, which does softpipe's arithmetic.

use super::image::depth_texel;
use super::{Level, Target};
use crate::context::Context;
use crate::raster::{channel_to_u8, DepthMode, DepthSampling, Filter, Image, MipFilter, SamplerState, SharedImage, Texture, Wrap};

/// The sampler of a blit from one level to the next.
const BLIT_SAMPLER: SamplerState = SamplerState {
    min_filter: Filter::Linear,
    mip_filter: MipFilter::None,
    mag_filter: Filter::Linear,
    wrap: [Wrap::ClampToEdge; 3],
    border: [0.0; 4],
    lod_bias: 0.0,
    min_lod: 0.0,
    max_lod: 0.0,
};

/// A level's size in texels: width, height and slices.
fn extent(level: &Level) -> [usize; 3] {
    [level.width, level.height, level.slices]
}

/// The level after `source` in a texture of `dims` dimensions: half its size in each of them
/// (at least 1), each texel `source` sampled at the texel's centre. `None` for a level without
/// texels.
fn next_level(source: &Level, dims: usize) -> Option<Level> {
    let image = source.image.as_ref()?.share();
    let [width, height, slices] = std::array::from_fn(|axis| if axis < dims { (extent(source)[axis] / 2).max(1) } else { extent(source)[axis] });
    let texture = match dims {
        3 => Texture::new_volume(vec![image], vec![source.slices], BLIT_SAMPLER)?,
        _ => Texture::new(vec![image], dims == 1, BLIT_SAMPLER)?,
    };
    let texture = match source.is_depth() {
        true => texture.with_depth(DepthSampling { compare: None, mode: DepthMode::Red, max: ((1u64 << source.depth_bits) - 1) as u32 }),
        false => texture,
    };
    let centre = |i: usize, n: usize| (i as f32 + 0.5) / n as f32;
    let texel = |x: usize, y: usize, z: usize| {
        let (s, t, r) = (centre(x, width), centre(y, height), centre(z, slices));
        if source.is_depth() {
            depth_texel(source.depth_bits, texture.sample_depth(s, t, 0.0, 0.0)[0] as f64)
        } else if dims == 3 {
            texture.sample_volume(s, t, r, 0.0).map(channel_to_u8)
        } else {
            texture.sample(s, t, 0.0).map(channel_to_u8)
        }
    };
    let texels = (0..slices).flat_map(|z| (0..height).flat_map(move |y| (0..width).map(move |x| (x, y, z)))).map(|(x, y, z)| texel(x, y, z)).collect();
    let image = SharedImage::new(Image::new(width, height * slices, texels));
    Some(Level { width, height, slices, image: Some(image), ..source.clone() })
}

impl Context {
    /// After level `level` of face `face` of the texture bound to `target` changed: when it is
    /// the base level and the texture generates its mipmaps, the face's levels after it are
    /// made again from it.
    pub(super) fn generate_mipmaps_after(&mut self, target: Target, face: usize, level: usize) {
        let object = self.textures.bound_mut(target, false);
        let p = object.params;
        if !p.generate_mipmap || level != p.base_level as usize {
            return;
        }
        let Some(mut source) = object.face_level(face, level).cloned() else { return };
        let last = (p.max_level.max(0) as usize).min(target.max_levels() - 1);
        for index in level + 1..=last {
            if extent(&source) == [1; 3] {
                break;
            }
            let Some(made) = next_level(&source, target.dims()) else { return };
            *object.slot_mut(face, index) = Some(made.clone());
            source = made;
        }
    }
}
