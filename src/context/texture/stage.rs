//! What the fragment stages are given of the texture state: for each unit in order, the
//! texture of its enabled target when it is complete (GL 1.4 section 3.8.10), as a sampler of
//! its levels, and the unit's environment. An incomplete texture disables its unit, as GL
//! says, and then the vertex stages carry no texture coordinates for it either.

use super::{Level, Target, TextureObject, MAX_LOD_BIAS, MAX_TEXTURE_UNITS};
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::raster::{Filter, MipFilter, SamplerState, Texture, Wrap};
use crate::vertex::texturing::{EnvMode, TextureEnv, TexturingStage};
use std::sync::Arc;

impl Context {
    /// The target unit `unit` textures from: the highest enabled one (cube maps, then 3D,
    /// then 2D, then 1D), `None` when none is enabled or glint does not keep its images (3D,
    /// cube).
    fn enabled_texture_target(&self, unit: usize) -> Option<Target> {
        let on = |cap| self.caps.unit_is_on(unit, cap);
        if on(GL_TEXTURE_CUBE_MAP) || on(GL_TEXTURE_3D) {
            return None;
        }
        if on(GL_TEXTURE_2D) {
            Some(Target::Texture2D)
        } else if on(GL_TEXTURE_1D) {
            Some(Target::Texture1D)
        } else {
            None
        }
    }

    /// Whether unit `unit` textures: an enabled target whose texture is complete.
    fn unit_textures(&self, unit: usize) -> bool {
        self.enabled_texture_target(unit).is_some_and(|target| complete_levels(self.textures.bound_on(unit, target)).is_some())
    }

    /// The units that texture, bit `u` for unit `u`.
    pub fn texturing_units(&self) -> u8 {
        (0..MAX_TEXTURE_UNITS).filter(|&unit| self.unit_textures(unit)).fold(0, |bits, unit| bits | 1 << unit)
    }

    /// The texturing stages of the units that texture, in order, each unit's coordinates at
    /// its varyings of `texcoords`.
    pub fn texturing_stages(&self, texcoords: &[Option<usize>; MAX_TEXTURE_UNITS]) -> Vec<TexturingStage> {
        (0..MAX_TEXTURE_UNITS).filter_map(|unit| self.texturing_stage(unit, texcoords[unit])).collect()
    }

    /// The texturing stage of unit `unit`, its coordinates at varying `texcoords`.
    fn texturing_stage(&self, unit: usize, texcoords: Option<usize>) -> Option<TexturingStage> {
        let target = self.enabled_texture_target(unit)?;
        let object = self.textures.bound_on(unit, target);
        let levels = complete_levels(object)?;
        let base = levels[0].base;
        let images = levels.iter().map(|l| l.image.as_ref().map(|i| i.share())).collect::<Option<Vec<_>>>()?;
        let env = &self.textures.units[unit].env;
        let sampler = sampler_state(object, base, env.lod_bias);
        let texture = Texture::new(images, target == Target::Texture1D, sampler)?;
        let env = TextureEnv { mode: env_mode(env.mode), base, color: env.color };
        Some(TexturingStage { texcoords: texcoords?, texture: Arc::new(texture), env })
    }
}

/// How `object`, of base format `base`, is sampled on a unit of LOD bias `unit_bias`.
fn sampler_state(object: &TextureObject, base: crate::vertex::texturing::BaseFormat, unit_bias: f32) -> SamplerState {
    let p = &object.params;
    let (min_filter, mip_filter) = min_filter(p.min_filter);
    let bias = (p.lod_bias + unit_bias).clamp(-MAX_LOD_BIAS, MAX_LOD_BIAS);
    // Mesa's state tracker: the minimum LOD at least 0, the two swapped when crossed.
    let (lo, hi) = (p.min_lod.max(0.0), p.max_lod);
    let (min_lod, max_lod) = if hi < lo { (hi, lo) } else { (lo, hi) };
    SamplerState {
        min_filter,
        mip_filter,
        mag_filter: if p.mag_filter == GL_NEAREST { Filter::Nearest } else { Filter::Linear },
        wrap: [wrap(p.wrap[0]), wrap(p.wrap[1])],
        border: base.expand(p.border_color.map(|c| c.clamp(0.0, 1.0))),
        lod_bias: bias,
        min_lod,
        max_lod,
    }
}

/// The levels a complete texture samples, its base level first: the base level alone for a
/// filter without mipmaps, else every level down to 1x1 (or GL_TEXTURE_MAX_LEVEL), each half
/// the one before with the base level's internal format. `None` when incomplete.
fn complete_levels(object: &TextureObject) -> Option<Vec<&Level>> {
    let p = &object.params;
    if p.base_level > p.max_level {
        return None;
    }
    let base_index = p.base_level as usize;
    let base = object.level(base_index).filter(|l| l.width > 0 && l.height > 0)?;
    if min_filter(p.min_filter).1 == MipFilter::None {
        return Some(vec![base]);
    }
    let largest = base.width.max(base.height);
    let last = (base_index + largest.ilog2() as usize).min(p.max_level as usize);
    let mut levels = vec![base];
    for index in base_index + 1..=last {
        let shift = index - base_index;
        let level = object.level(index)?;
        let expected = ((base.width >> shift).max(1), (base.height >> shift).max(1));
        if (level.width, level.height) != expected || level.internal_format != base.internal_format {
            return None;
        }
        levels.push(level);
    }
    Some(levels)
}

fn min_filter(filter: GLenum) -> (Filter, MipFilter) {
    match filter {
        GL_NEAREST => (Filter::Nearest, MipFilter::None),
        GL_LINEAR => (Filter::Linear, MipFilter::None),
        GL_NEAREST_MIPMAP_NEAREST => (Filter::Nearest, MipFilter::Nearest),
        GL_LINEAR_MIPMAP_NEAREST => (Filter::Linear, MipFilter::Nearest),
        GL_NEAREST_MIPMAP_LINEAR => (Filter::Nearest, MipFilter::Linear),
        _ => (Filter::Linear, MipFilter::Linear),
    }
}

fn wrap(mode: GLenum) -> Wrap {
    match mode {
        GL_CLAMP => Wrap::Clamp,
        GL_CLAMP_TO_EDGE => Wrap::ClampToEdge,
        GL_CLAMP_TO_BORDER => Wrap::ClampToBorder,
        GL_MIRRORED_REPEAT => Wrap::MirroredRepeat,
        _ => Wrap::Repeat,
    }
}

fn env_mode(mode: GLenum) -> EnvMode {
    match mode {
        GL_DECAL => EnvMode::Decal,
        GL_BLEND => EnvMode::Blend,
        GL_REPLACE => EnvMode::Replace,
        GL_ADD => EnvMode::Add,
        _ => EnvMode::Modulate,
    }
}
