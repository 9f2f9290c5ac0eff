//! glTexParameter, glGetTexParameter and glGetTexLevelParameter.

use super::{ImageTarget, Target, TexParams};
use crate::context::plans::Derived;
use crate::context::get::{ValueKind, Values};
use crate::context::lighting::ParamShape;
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::vertex::texturing::BaseFormat;

/// Whether `value` is one of `allowed` (an enum given as a float or an integer).
fn one_of(value: f32, allowed: &[GLenum]) -> Option<GLenum> {
    let e = value as i64;
    (e as f32 == value).then_some(e as GLenum).filter(|e| allowed.contains(e))
}

const MIN_FILTERS: &[GLenum] = &[GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR];
const MAG_FILTERS: &[GLenum] = &[GL_NEAREST, GL_LINEAR];
const COMPARE_FUNCS: &[GLenum] = &[GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS];
const WRAPS: &[GLenum] = &[GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT];

/// How many values glTexParameter{i,f}v reads for `pname`, and whether integers are colours
/// (normalized) rather than values.
pub fn tex_param_shape(pname: GLenum) -> Option<ParamShape> {
    Some(super::vector_shape(pname, GL_TEXTURE_BORDER_COLOR))
}

impl Context {
    /// glTexParameter{i,f}{,v}: `params` as floats (integer forms convert by value, and
    /// GL_TEXTURE_BORDER_COLOR's integers are normalized by the caller).
    pub fn tex_parameter(&mut self, target: GLenum, pname: GLenum, params: &[f32]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let target = match Target::from_gl(target) {
            Some((target, false)) => target,
            _ => return self.record_unsupported_target(target),
        };
        let Some(&value) = params.first() else { return self.record_error(GL_INVALID_ENUM) };
        let mut p: TexParams = self.textures.bound(target, false).params;
        let result = match pname {
            GL_TEXTURE_MIN_FILTER => one_of(value, MIN_FILTERS).map(|f| p.min_filter = f).ok_or(GL_INVALID_ENUM),
            GL_TEXTURE_MAG_FILTER => one_of(value, MAG_FILTERS).map(|f| p.mag_filter = f).ok_or(GL_INVALID_ENUM),
            GL_TEXTURE_WRAP_S => one_of(value, WRAPS).map(|w| p.wrap[0] = w).ok_or(GL_INVALID_ENUM),
            GL_TEXTURE_WRAP_T => one_of(value, WRAPS).map(|w| p.wrap[1] = w).ok_or(GL_INVALID_ENUM),
            GL_TEXTURE_WRAP_R => one_of(value, WRAPS).map(|w| p.wrap[2] = w).ok_or(GL_INVALID_ENUM),
            GL_TEXTURE_BORDER_COLOR if params.len() >= 4 => Ok(p.border_color.copy_from_slice(&params[..4])),
            GL_TEXTURE_PRIORITY => Ok(p.priority = value.clamp(0.0, 1.0)),
            GL_TEXTURE_MIN_LOD => Ok(p.min_lod = value),
            GL_TEXTURE_MAX_LOD => Ok(p.max_lod = value),
            GL_TEXTURE_BASE_LEVEL if value < 0.0 => Err(GL_INVALID_VALUE),
            GL_TEXTURE_BASE_LEVEL => Ok(p.base_level = value as i32),
            GL_TEXTURE_MAX_LEVEL if value < 0.0 => Err(GL_INVALID_VALUE),
            GL_TEXTURE_MAX_LEVEL => Ok(p.max_level = value as i32),
            GL_TEXTURE_LOD_BIAS => Ok(p.lod_bias = value),
            GL_GENERATE_MIPMAP => Ok(p.generate_mipmap = value != 0.0),
            GL_TEXTURE_COMPARE_MODE => one_of(value, &[GL_NONE, GL_COMPARE_R_TO_TEXTURE]).map(|m| p.compare = m != GL_NONE).ok_or(GL_INVALID_ENUM),
            GL_TEXTURE_COMPARE_FUNC => one_of(value, COMPARE_FUNCS).map(|f| p.compare_func = f).ok_or(GL_INVALID_ENUM),
            GL_TEXTURE_MAX_ANISOTROPY_EXT if !(value >= 1.0) => Err(GL_INVALID_VALUE),
            // Mesa keeps it clamped to the largest.
            GL_TEXTURE_MAX_ANISOTROPY_EXT => Ok(p.max_anisotropy = value.min(super::MAX_ANISOTROPY)),
            GL_DEPTH_TEXTURE_MODE => one_of(value, &[GL_LUMINANCE, GL_INTENSITY, GL_ALPHA, GL_RED]).map(|m| p.depth_mode = m).ok_or(GL_INVALID_ENUM),
            _ => Err(GL_INVALID_ENUM),
        };
        if let Err(error) = result {
            return self.record_error(error);
        }
        self.textures.bound_mut(target, false).params = p;
        self.invalidate(Derived::All);
    }

    /// glGetTexParameter{i,f}v: `None` for an error (recorded).
    pub fn get_tex_parameter(&mut self, target: GLenum, pname: GLenum) -> Option<Values> {
        if self.refuse_inside_begin_end() {
            return None;
        }
        let Some((target, false)) = Target::from_gl(target) else {
            self.record_unsupported_target(target);
            return None;
        };
        let p = &self.textures.bound(target, false).params;
        let e = |v: GLenum| Values::ints(&[v as i32]);
        let value = match pname {
            GL_TEXTURE_MIN_FILTER => e(p.min_filter),
            GL_TEXTURE_MAG_FILTER => e(p.mag_filter),
            GL_TEXTURE_WRAP_S => e(p.wrap[0]),
            GL_TEXTURE_WRAP_T => e(p.wrap[1]),
            GL_TEXTURE_WRAP_R => e(p.wrap[2]),
            GL_TEXTURE_BORDER_COLOR => Values::new(ValueKind::Normalized, &p.border_color.map(f64::from)),
            // Mesa's integer form maps it as a colour (1.0 is 2^31 - 1).
            GL_TEXTURE_PRIORITY => Values::normalized(&[p.priority as f64]),
            GL_TEXTURE_RESIDENT => Values::bools(&[true]),
            GL_TEXTURE_MIN_LOD => Values::floats(&[p.min_lod]),
            GL_TEXTURE_MAX_LOD => Values::floats(&[p.max_lod]),
            GL_TEXTURE_BASE_LEVEL => Values::ints(&[p.base_level]),
            GL_TEXTURE_MAX_LEVEL => Values::ints(&[p.max_level]),
            GL_TEXTURE_LOD_BIAS => Values::floats(&[p.lod_bias]),
            GL_GENERATE_MIPMAP => Values::bools(&[p.generate_mipmap]),
            GL_TEXTURE_COMPARE_MODE => e(if p.compare { GL_COMPARE_R_TO_TEXTURE } else { GL_NONE }),
            GL_TEXTURE_COMPARE_FUNC => e(p.compare_func),
            GL_DEPTH_TEXTURE_MODE => e(p.depth_mode),
            GL_TEXTURE_MAX_ANISOTROPY_EXT => Values::floats(&[p.max_anisotropy]),
            _ => {
                self.record_error(GL_INVALID_ENUM);
                return None;
            }
        };
        Some(value)
    }

    /// glGetTexLevelParameter{i,f}v: a level that has no image answers zeros (and
    /// GL_TEXTURE_INTERNAL_FORMAT GL_RGBA, as Mesa's empty images do).
    pub fn get_tex_level_parameter(&mut self, target: GLenum, level: i32, pname: GLenum) -> Option<Values> {
        if self.refuse_inside_begin_end() {
            return None;
        }
        let Some(ImageTarget { target, face, proxy }) = ImageTarget::from_gl(target) else {
            self.record_unsupported_target(target);
            return None;
        };
        if !(0..target.max_levels() as i32).contains(&level) {
            self.record_error(GL_INVALID_VALUE);
            return None;
        }
        let image = self.textures.bound(target, proxy).face_level(face, level as usize);
        let (width, height, internal, base) = match image {
            Some(l) => (l.width as i32, l.height as i32, l.internal_format as i32, Some(l.base).filter(|_| !l.is_depth())),
            None => (0, 0, GL_RGBA as i32, None),
        };
        let bits = |present: fn(BaseFormat) -> bool| Values::ints(&[if base.is_some_and(present) { 8 } else { 0 }]);
        let value = match pname {
            GL_TEXTURE_WIDTH => Values::ints(&[width]),
            GL_TEXTURE_HEIGHT => Values::ints(&[height]),
            GL_TEXTURE_DEPTH => Values::ints(&[image.map_or(0, |l| l.slices as i32)]),
            GL_TEXTURE_BORDER => Values::ints(&[0]),
            GL_TEXTURE_INTERNAL_FORMAT => Values::ints(&[internal]),
            GL_TEXTURE_RED_SIZE => bits(|b| matches!(b, BaseFormat::Red | BaseFormat::Rgb | BaseFormat::Rgba)),
            GL_TEXTURE_GREEN_SIZE | GL_TEXTURE_BLUE_SIZE => bits(|b| matches!(b, BaseFormat::Rgb | BaseFormat::Rgba)),
            GL_TEXTURE_ALPHA_SIZE => bits(|b| matches!(b, BaseFormat::Alpha | BaseFormat::LuminanceAlpha | BaseFormat::Rgba)),
            GL_TEXTURE_LUMINANCE_SIZE => bits(|b| matches!(b, BaseFormat::Luminance | BaseFormat::LuminanceAlpha)),
            GL_TEXTURE_INTENSITY_SIZE => bits(|b| b == BaseFormat::Intensity),
            GL_TEXTURE_DEPTH_SIZE => Values::ints(&[image.map_or(0, |l| l.depth_bits as i32)]),
            _ => {
                self.record_error(GL_INVALID_ENUM);
                return None;
            }
        };
        Some(value)
    }
}
