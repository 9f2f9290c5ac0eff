//! What the fragment stages are given of the texture state: for each unit in order, the
//! texture of its enabled target when it is complete (GL 1.4 section 3.8.10), as a sampler of
//! its levels, and the unit's environment. An incomplete texture disables its unit, as GL
//! says, and then the vertex stages carry no texture coordinates for it either.

use super::{Level, Target, TextureObject, MAX_LOD_BIAS, MAX_TEXTURE_UNITS};
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use super::env::CombineState;
use crate::raster::{DepthMode, DepthSampling, Filter, MipFilter, SamplerState, Texture, Wrap};
use crate::vertex::combine::{Combine, CombineArg, CombineFunction, CombineOperand, CombineSource};
use crate::vertex::texturing::{BaseFormat, EnvMode, TextureEnv, TexturingStage};
use std::sync::Arc;

impl Context {
    /// The target unit `unit` textures from: the highest enabled one (cube maps, then 3D,
    /// then 2D, then 1D), `None` when none is enabled.
    fn enabled_texture_target(&self, unit: usize) -> Option<Target> {
        let on = |cap| self.caps.unit_is_on(unit, cap);
        if on(GL_TEXTURE_CUBE_MAP) {
            Some(Target::TextureCube)
        } else if on(GL_TEXTURE_3D) {
            Some(Target::Texture3D)
        } else if on(GL_TEXTURE_2D) {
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
        let stages: Vec<(usize, TexturingStage)> = (0..MAX_TEXTURE_UNITS).filter_map(|unit| Some((unit, self.texturing_stage(unit, texcoords[unit])?))).collect();
        let stage_of = |unit: usize| stages.iter().position(|&(u, _)| u == unit);
        let combines: Vec<Option<Combine>> = stages.iter().map(|&(unit, _)| self.unit_combine(unit, &stage_of)).collect();
        stages.into_iter().zip(combines).map(|((_, stage), combine)| TexturingStage { combine, ..stage }).collect()
    }

    /// The texturing stage of unit `unit`, its coordinates at varying `texcoords`, without its
    /// combine (the stages' order gives it, [`Context::unit_combine`]).
    fn texturing_stage(&self, unit: usize, texcoords: Option<usize>) -> Option<TexturingStage> {
        let target = self.enabled_texture_target(unit)?;
        let object = self.textures.bound_on(unit, target);
        let faces = complete_faces(object, target)?;
        let depth = depth_sampling(object, faces[0][0]);
        // A depth texture meets the environment as its GL_DEPTH_TEXTURE_MODE's format.
        let base = depth.map_or(faces[0][0].base, |d| depth_mode_format(d.mode));
        let shared = |levels: &Vec<&Level>| levels.iter().map(|l| l.image.as_ref().map(|i| i.share())).collect::<Option<Vec<_>>>();
        let mut images = faces.iter().map(shared).collect::<Option<Vec<_>>>()?;
        let env = &self.textures.units[unit].env;
        let sampler = sampler_state(object, if depth.is_some() { BaseFormat::Rgba } else { base }, env.lod_bias);
        let texture = match target {
            Target::TextureCube => Texture::new_cube(images, sampler)?,
            Target::Texture3D => Texture::new_volume(images.pop()?, faces[0].iter().map(|l| l.slices).collect(), sampler)?,
            _ => Texture::new(images.pop()?, target == Target::Texture1D, sampler)?,
        };
        let texture = texture.with_anisotropy(object.params.max_anisotropy);
        let texture = match depth {
            Some(depth) => texture.with_depth(depth),
            None => texture,
        };
        let env = TextureEnv { mode: env_mode(env.mode), base, color: env.color };
        Some(TexturingStage { texcoords: texcoords?, texture: Arc::new(texture), env, combine: None })
    }

    /// Unit `unit`'s GL_COMBINE, its texture sources as the indices of their units' stages
    /// (`stage_of`); `None` for the other environments. A combine that reads the texture of a
    /// unit that does not texture passes the previous colour on: GL 1.4 section 3.8.13 has it
    /// blend as if it were disabled (README: softpipe reads black there).
    fn unit_combine(&self, unit: usize, stage_of: &dyn Fn(usize) -> Option<usize>) -> Option<Combine> {
        let env = &self.textures.units[unit].env;
        (env.mode == GL_COMBINE).then(|| combine(&env.combine, unit, stage_of).unwrap_or(Combine::PASS_THROUGH))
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
        wrap: p.wrap.map(wrap),
        border: base.expand(p.border_color.map(|c| c.clamp(0.0, 1.0))),
        lod_bias: bias,
        min_lod,
        max_lod,
    }
}

/// How a depth texture whose base level is `base` is read; `None` for colours.
fn depth_sampling(object: &TextureObject, base: &Level) -> Option<DepthSampling> {
    let p = &object.params;
    let mode = match p.depth_mode {
        GL_INTENSITY => DepthMode::Intensity,
        GL_ALPHA => DepthMode::Alpha,
        GL_RED => DepthMode::Red,
        _ => DepthMode::Luminance,
    };
    let compare = p.compare.then(|| crate::context::plans::depth_func(p.compare_func));
    base.is_depth().then(|| DepthSampling { compare, mode, max: ((1u64 << base.depth_bits) - 1) as u32 })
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
    let base = object.face_level(face, base_index).filter(|l| l.width > 0 && l.height > 0 && l.slices > 0)?;
    if min_filter(p.min_filter).1 == MipFilter::None {
        return Some(vec![base]);
    }
    let largest = base.width.max(base.height).max(base.slices);
    let last = (base_index + largest.ilog2() as usize).min(p.max_level as usize);
    let mut levels = vec![base];
    for index in base_index + 1..=last {
        let shift = index - base_index;
        let level = object.face_level(face, index)?;
        let expected = [base.width, base.height, base.slices].map(|n| (n >> shift).max(1));
        if [level.width, level.height, level.slices] != expected || level.internal_format != base.internal_format {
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

/// The combine of unit `unit`'s state, its texture sources as stage indices (`stage_of`);
/// `None` when one names a unit that does not texture.
fn combine(c: &CombineState, unit: usize, stage_of: &dyn Fn(usize) -> Option<usize>) -> Option<Combine> {
    let source = |source: GLenum| -> Option<CombineSource> {
        Some(match source {
            GL_TEXTURE => CombineSource::Texel(stage_of(unit)?),
            GL_CONSTANT => CombineSource::Constant,
            GL_PRIMARY_COLOR => CombineSource::PrimaryColor,
            GL_PREVIOUS => CombineSource::Previous,
            GL_ZERO => CombineSource::Zero,
            GL_ONE => CombineSource::One,
            texture => CombineSource::Texel(stage_of(super::units::unit_of(texture)?)?),
        })
    };
    let operand = |operand: GLenum| match operand {
        GL_SRC_COLOR => CombineOperand::Color,
        GL_ONE_MINUS_SRC_COLOR => CombineOperand::OneMinusColor,
        GL_SRC_ALPHA => CombineOperand::Alpha,
        _ => CombineOperand::OneMinusAlpha,
    };
    let args = |sources: &[GLenum; 3], operands: &[GLenum; 3], count: usize| -> Option<[CombineArg; 3]> {
        let mut args = [CombineArg { source: CombineSource::Zero, operand: CombineOperand::Color }; 3];
        for n in 0..count {
            args[n] = CombineArg { source: source(sources[n])?, operand: operand(operands[n]) };
        }
        Some(args)
    };
    let (rgb, alpha) = (combine_function(c.rgb), combine_function(c.alpha));
    let alpha_read = if rgb == CombineFunction::Dot3Rgba { 0 } else { alpha.arguments() };
    Some(Combine {
        rgb,
        alpha,
        rgb_args: args(&c.source_rgb, &c.operand_rgb, rgb.arguments())?,
        alpha_args: args(&c.source_alpha, &c.operand_alpha, alpha_read)?,
        rgb_scale: c.rgb_scale,
        alpha_scale: c.alpha_scale,
    })
}

fn combine_function(function: GLenum) -> CombineFunction {
    match function {
        GL_REPLACE => CombineFunction::Replace,
        GL_ADD => CombineFunction::Add,
        GL_ADD_SIGNED => CombineFunction::AddSigned,
        GL_INTERPOLATE => CombineFunction::Interpolate,
        GL_SUBTRACT => CombineFunction::Subtract,
        GL_DOT3_RGB => CombineFunction::Dot3Rgb,
        GL_DOT3_RGBA => CombineFunction::Dot3Rgba,
        _ => CombineFunction::Modulate,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Unit `unit` enabled with a complete 1x1 texture.
    fn textured(c: &mut Context, unit: usize) {
        c.active_texture(GL_TEXTURE0 + unit as GLenum);
        let texel = [200u8, 100, 50, 255];
        // SAFETY: the image is one RGBA texel.
        let image = unsafe { c.read_tex_image(2, GL_TEXTURE_2D, 0, GL_RGBA as i32, [1, 1, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE, texel.as_ptr().cast()) };
        c.tex_image(image);
        c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &[GL_NEAREST as f32]);
        c.set_capability(GL_TEXTURE_2D, true);
    }

    fn unit_zero_combine(c: &Context) -> Option<Combine> {
        c.texturing_stages(&[Some(8); MAX_TEXTURE_UNITS])[0].combine
    }

    #[test]
    fn a_combine_reading_a_unit_that_does_not_texture_blends_as_if_disabled() {
        let mut c = Context::new(8, 8);
        textured(&mut c, 0);
        textured(&mut c, 2);
        assert_eq!(c.texturing_units(), 0b101);
        c.active_texture(GL_TEXTURE0);
        assert_eq!(unit_zero_combine(&c), None, "GL_MODULATE");
        c.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[GL_COMBINE as f32]);
        c.tex_env(GL_TEXTURE_ENV, GL_SOURCE1_RGB, &[GL_TEXTURE2 as f32]);
        assert_eq!(unit_zero_combine(&c).unwrap().rgb_args[1].source, CombineSource::Texel(1), "unit 2 textures");
        c.tex_env(GL_TEXTURE_ENV, GL_SOURCE1_RGB, &[GL_TEXTURE1 as f32]);
        assert_eq!(unit_zero_combine(&c), Some(Combine::PASS_THROUGH), "unit 1 does not texture");
        assert_eq!(c.texturing_stages(&[Some(8); MAX_TEXTURE_UNITS]).len(), 2, "unit 0 still samples, for the units after it");
        // An argument the function does not read names nothing.
        c.tex_env(GL_TEXTURE_ENV, GL_COMBINE_RGB, &[GL_REPLACE as f32]);
        assert_eq!(unit_zero_combine(&c).unwrap().rgb, CombineFunction::Replace);
        assert_eq!(c.take_error(), GL_NO_ERROR);
    }

    #[test]
    fn a_crossbar_source_is_the_index_of_its_units_stage() {
        let mut c = Context::new(8, 8);
        textured(&mut c, 1);
        textured(&mut c, 3);
        c.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[GL_COMBINE as f32]);
        c.tex_env(GL_TEXTURE_ENV, GL_SOURCE0_RGB, &[GL_TEXTURE1 as f32]);
        let stages = c.texturing_stages(&[Some(8); MAX_TEXTURE_UNITS]);
        let combine = stages[1].combine.expect("unit 3 combines");
        assert_eq!(combine.rgb_args[0].source, CombineSource::Texel(0), "unit 1's stage");
        assert_eq!(combine.rgb_args[1].source, CombineSource::Previous);
        assert_eq!(combine.alpha_args[0].source, CombineSource::Texel(1), "GL_TEXTURE: its own");
    }
}
