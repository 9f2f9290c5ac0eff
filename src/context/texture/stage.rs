//! What the fragment stages are given of the texture state: for each unit in order, the
//! texture of its enabled target when it is complete (GL 1.4 section 3.8.10), as a sampler of
//! its levels, and the unit's environment. An incomplete texture disables its unit, as GL
//! says, and then the vertex stages carry no texture coordinates for it either.

use super::{Level, Target, TextureObject, MAX_LOD_BIAS, MAX_TEXTURE_UNITS};
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::raster::{DepthMode, DepthSampling, Filter, MipFilter, SamplerState, Texture, Wrap};
use crate::vertex::texturing::{BaseFormat, EnvMode, TextureEnv, TexturingStage};
use std::sync::Arc;

impl Context {
    /// The target unit `unit` textures from: the highest enabled one (cube maps, then 3D,
    /// then 2D, then 1D), `None` when none is enabled or glint does not keep its images (3D).
    fn enabled_texture_target(&self, unit: usize) -> Option<Target> {
        let on = |cap| self.caps.unit_is_on(unit, cap);
        if on(GL_TEXTURE_CUBE_MAP) {
            return Some(Target::TextureCube);
        }
        if on(GL_TEXTURE_3D) {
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
        self.enabled_texture_target(unit).is_some_and(|target| complete_faces(self.textures.bound_on(unit, target), target).is_some())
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
        let faces = complete_faces(object, target)?;
        let depth = depth_sampling(object, target, faces[0][0]);
        // A depth texture meets the environment as its GL_DEPTH_TEXTURE_MODE's format.
        let base = depth.map_or(faces[0][0].base, |d| depth_mode_format(d.mode));
        let shared = |levels: &Vec<&Level>| levels.iter().map(|l| l.image.as_ref().map(|i| i.share())).collect::<Option<Vec<_>>>();
        let mut images = faces.iter().map(shared).collect::<Option<Vec<_>>>()?;
        let env = &self.textures.units[unit].env;
        let sampler = sampler_state(object, if depth.is_some() { BaseFormat::Rgba } else { base }, env.lod_bias);
        let texture = match target {
            Target::TextureCube => Texture::new_cube(images, sampler)?,
            _ => Texture::new(images.pop()?, target == Target::Texture1D, sampler)?,
        };
        let texture = match depth {
            Some(depth) => texture.with_depth(depth),
            None => texture.with_anisotropy(object.params.max_anisotropy),
        };
        let env = TextureEnv { mode: env_mode(env.mode), base, color: env.color };
        Some(TexturingStage { texcoords: texcoords?, texture: Arc::new(texture), env })
    }
}

/// How `object`, of base format `base`, is sampled on a unit of LOD bias `unit_bias`.
fn sampler_state(object: &TextureObject, base: BaseFormat, unit_bias: f32) -> SamplerState {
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

/// How a depth texture whose base level is `base` is read; `None` for colours.
fn depth_sampling(object: &TextureObject, target: Target, base: &Level) -> Option<DepthSampling> {
    let p = &object.params;
    let mode = match p.depth_mode {
        GL_INTENSITY => DepthMode::Intensity,
        GL_ALPHA => DepthMode::Alpha,
        GL_RED => DepthMode::Red,
        _ => DepthMode::Luminance,
    };
    let compare = p.compare.then(|| crate::context::plans::depth_func(p.compare_func));
    // A depth cube map samples as colours would (its comparison takes q: not kept yet).
    (base.is_depth() && target != Target::TextureCube).then(|| DepthSampling { compare, mode, max: ((1u64 << base.depth_bits) - 1) as u32 })
}

fn depth_mode_format(mode: DepthMode) -> BaseFormat {
    match mode {
        DepthMode::Luminance => BaseFormat::Luminance,
        DepthMode::Intensity => BaseFormat::Intensity,
        DepthMode::Alpha => BaseFormat::Alpha,
        DepthMode::Red => BaseFormat::Red,
    }
}

/// The levels of each face of a complete texture (one face but for a cube map), as
/// [`complete_levels`] finds them; a cube map's base levels must also be alike: square, of one
/// size and one internal format (GL 1.3's cube completeness). `None` when incomplete.
fn complete_faces(object: &TextureObject, target: Target) -> Option<Vec<Vec<&Level>>> {
    let faces = (0..target.faces()).map(|face| complete_levels(object, face)).collect::<Option<Vec<_>>>()?;
    let first = faces[0][0];
    let alike = |l: &&Level| l.width == first.width && l.height == first.height && l.internal_format == first.internal_format;
    (target != Target::TextureCube || faces.iter().all(|f| alike(&f[0]) && f[0].width == f[0].height)).then_some(faces)
}

/// The levels a complete texture samples of face `face`, its base level first: the base level
/// alone for a filter without mipmaps, else every level down to 1x1 (or GL_TEXTURE_MAX_LEVEL),
/// each half the one before with the base level's internal format. `None` when incomplete.
fn complete_levels(object: &TextureObject, face: usize) -> Option<Vec<&Level>> {
    let p = &object.params;
    if p.base_level > p.max_level {
        return None;
    }
    let base_index = p.base_level as usize;
    let base = object.face_level(face, base_index).filter(|l| l.width > 0 && l.height > 0)?;
    if min_filter(p.min_filter).1 == MipFilter::None {
        return Some(vec![base]);
    }
    let largest = base.width.max(base.height);
    let last = (base_index + largest.ilog2() as usize).min(p.max_level as usize);
    let mut levels = vec![base];
    for index in base_index + 1..=last {
        let shift = index - base_index;
        let level = object.face_level(face, index)?;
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
