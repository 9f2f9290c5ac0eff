//! GL_GENERATE_MIPMAP (GL 1.4): a change of a texture's base level remakes every level after
//! it, down to 1x1 or GL_TEXTURE_MAX_LEVEL, with the base level's internal format.
//!
//! Mesa's state tracker generates the levels on softpipe by blitting each level into the next
//! with linear filtering: every texel of a level is the previous level bilinearly sampled at
//! the texel's centre, clamped to the edge, in softpipe's float arithmetic, and rounded to 8
//! bits (measured: a 2x2 average of 148.5 gives 149 and one of 90.5 gives 90, as that float
//! arithmetic does; a 5-texel row halves to the texels at 1.25 and 3.75, not to box sums).
//! glint samples with its own sampler, which does softpipe's arithmetic.

use super::{Level, Target};
use crate::context::Context;
use crate::raster::{channel_to_u8, Filter, Image, MipFilter, SamplerState, SharedImage, Texture, Wrap};
use std::sync::Arc;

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

/// The level after `source`, half its size in each dimension (at least 1).
fn next_level(source: &Arc<Image>, one_dimensional: bool) -> Image {
    let width = (source.width() / 2).max(1);
    let height = if one_dimensional { 1 } else { (source.height() / 2).max(1) };
    let texture = Texture::new(vec![source.clone()], one_dimensional, BLIT_SAMPLER);
    let texels = (0..height)
        .flat_map(|y| (0..width).map(move |x| (x, y)))
        .map(|(x, y)| {
            let s = (x as f32 + 0.5) / width as f32;
            let t = (y as f32 + 0.5) / height as f32;
            texture.as_ref().map_or([0; 4], |texture| texture.sample(s, t, 0.0).map(channel_to_u8))
        })
        .collect();
    Image::new(width, height, texels)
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
        // Depth and 3D textures keep their levels (Mesa generates them too: not done yet).
        if target == Target::Texture3D {
            return;
        }
        let Some(base) = object.face_level(face, level).filter(|l| !l.is_depth()).cloned() else { return };
        let Some(mut source) = base.image.as_ref().map(|i| i.share()) else { return };
        let one_dimensional = target.dims() == 1;
        let last = (p.max_level.max(0) as usize).min(target.max_levels() - 1);
        for index in level + 1..=last {
            if source.width() == 1 && source.height() == 1 {
                break;
            }
            let image = next_level(&source, one_dimensional);
            let (width, height) = (image.width(), image.height());
            let shared = SharedImage::new(image);
            source = shared.share();
            *object.slot_mut(face, index) = Some(Level { width, height, image: Some(shared), ..base.clone() });
        }
    }
}
