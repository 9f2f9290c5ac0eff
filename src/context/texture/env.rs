//! glTexEnv and glGetTexEnv: the texture environment of the active unit, GL_COMBINE's
//! (ARB_texture_env_combine, _crossbar and _dot3, as GL 1.3 and 1.4 have them) with it.

use crate::context::plans::Derived;
use crate::context::get::{ValueKind, Values};
use crate::context::lighting::ParamShape;
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;

const MODES: &[GLenum] = &[GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD, GL_COMBINE];
const RGB_FUNCTIONS: &[GLenum] = &[GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA];
/// The alpha functions: the RGB ones but the dot products.
const ALPHA_FUNCTIONS: &[GLenum] = &[GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT];
const RGB_OPERANDS: &[GLenum] = &[GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA];
const ALPHA_OPERANDS: &[GLenum] = &[GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA];

/// GL_COMBINE's state of a unit (GL 1.4 table 6.20).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CombineState {
    pub rgb: GLenum,
    pub alpha: GLenum,
    pub source_rgb: [GLenum; 3],
    pub source_alpha: [GLenum; 3],
    pub operand_rgb: [GLenum; 3],
    pub operand_alpha: [GLenum; 3],
    pub rgb_scale: f32,
    pub alpha_scale: f32,
}

impl Default for CombineState {
    fn default() -> Self {
        let sources = [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT];
        CombineState {
            rgb: GL_MODULATE,
            alpha: GL_MODULATE,
            source_rgb: sources,
            source_alpha: sources,
            operand_rgb: [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA],
            operand_alpha: [GL_SRC_ALPHA; 3],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
        }
    }
}

/// Whether `source` may be a combine source: GL's, and GL_ZERO and GL_ONE, which Mesa takes
/// too (ATI_texture_env_combine3).
fn is_source(source: GLenum) -> bool {
    matches!(source, GL_TEXTURE | GL_CONSTANT | GL_PRIMARY_COLOR | GL_PREVIOUS | GL_ZERO | GL_ONE) || super::units::unit_of(source).is_some()
}

/// The index `n` of a pname of three (GL_SOURCEn_RGB...) that starts at `first`.
fn argument(pname: GLenum, first: GLenum) -> Option<usize> {
    pname.checked_sub(first).map(|n| n as usize).filter(|&n| n < 3)
}

/// How many values glTexEnv{i,f}v reads for `pname`, and whether integers are colours.
pub fn env_param_shape(pname: GLenum) -> Option<ParamShape> {
    Some(super::vector_shape(pname, GL_TEXTURE_ENV_COLOR))
}

impl Context {
    /// glTexEnv{i,f}{,v}: `params` as floats (GL_TEXTURE_ENV_COLOR's integers normalized by
    /// the caller).
    pub fn tex_env(&mut self, target: GLenum, pname: GLenum, params: &[f32]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(&value) = params.first() else { return self.record_error(GL_INVALID_ENUM) };
        if (target, pname) == (GL_POINT_SPRITE, GL_COORD_REPLACE) {
            return match self.set_coord_replace(self.textures.active, value) {
                Ok(()) => self.invalidate(Derived::DrawState),
                Err(error) => self.record_error(error),
            };
        }
        let env = &mut self.textures.unit_mut().env;
        let result = match (target, pname) {
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => set_enum(&mut env.mode, value, MODES),
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) if params.len() >= 4 => Ok(env.color = std::array::from_fn(|i| params[i].clamp(0.0, 1.0))),
            (GL_TEXTURE_ENV, _) => set_combine(&mut env.combine, pname, value),
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => Ok(env.lod_bias = value),
            _ => Err(GL_INVALID_ENUM),
        };
        if let Err(error) = result {
            return self.record_error(error);
        }
        self.invalidate(Derived::DrawState);
    }

    /// glGetTexEnv{i,f}v: `None` for an error (recorded).
    pub fn get_tex_env(&mut self, target: GLenum, pname: GLenum) -> Option<Values> {
        if self.refuse_inside_begin_end() {
            return None;
        }
        let env = &self.textures.unit().env;
        let c = &env.combine;
        let int = |e: GLenum| Some(Values::ints(&[e as i32]));
        let value = match (target, pname) {
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => int(env.mode),
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => Some(Values::new(ValueKind::Normalized, &env.color.map(f64::from))),
            (GL_TEXTURE_ENV, GL_COMBINE_RGB) => int(c.rgb),
            (GL_TEXTURE_ENV, GL_COMBINE_ALPHA) => int(c.alpha),
            (GL_TEXTURE_ENV, GL_RGB_SCALE) => Some(Values::floats(&[c.rgb_scale])),
            (GL_TEXTURE_ENV, GL_ALPHA_SCALE) => Some(Values::floats(&[c.alpha_scale])),
            (GL_TEXTURE_ENV, _) => [(GL_SOURCE0_RGB, &c.source_rgb), (GL_SOURCE0_ALPHA, &c.source_alpha), (GL_OPERAND0_RGB, &c.operand_rgb), (GL_OPERAND0_ALPHA, &c.operand_alpha)]
                .iter()
                .find_map(|&(first, values)| argument(pname, first).map(|n| values[n]))
                .and_then(int),
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => Some(Values::floats(&[env.lod_bias])),
            (GL_POINT_SPRITE, GL_COORD_REPLACE) => Some(Values::bools(&[self.points.coord_replace & (1 << self.textures.active) != 0])),
            _ => None,
        };
        if value.is_none() {
            self.record_error(GL_INVALID_ENUM);
        }
        value
    }
}

/// Sets `slot` to the enum `value` names if it is one of `allowed`.
fn set_enum(slot: &mut GLenum, value: f32, allowed: &[GLenum]) -> Result<(), GLenum> {
    match allowed.iter().find(|&&e| e as f32 == value) {
        Some(&e) => Ok(*slot = e),
        None => Err(GL_INVALID_ENUM),
    }
}

/// glTexEnv of a GL_COMBINE pname; GL_INVALID_ENUM for any other pname.
fn set_combine(c: &mut CombineState, pname: GLenum, value: f32) -> Result<(), GLenum> {
    let scale = |slot: &mut f32| if [1.0, 2.0, 4.0].contains(&value) { Ok(*slot = value) } else { Err(GL_INVALID_VALUE) };
    let source = |slot: &mut GLenum| if is_source(value as GLenum) && value == (value as GLenum) as f32 { Ok(*slot = value as GLenum) } else { Err(GL_INVALID_ENUM) };
    match pname {
        GL_COMBINE_RGB => set_enum(&mut c.rgb, value, RGB_FUNCTIONS),
        GL_COMBINE_ALPHA => set_enum(&mut c.alpha, value, ALPHA_FUNCTIONS),
        GL_RGB_SCALE => scale(&mut c.rgb_scale),
        GL_ALPHA_SCALE => scale(&mut c.alpha_scale),
        _ => {
            if let Some(n) = argument(pname, GL_SOURCE0_RGB) {
                source(&mut c.source_rgb[n])
            } else if let Some(n) = argument(pname, GL_SOURCE0_ALPHA) {
                source(&mut c.source_alpha[n])
            } else if let Some(n) = argument(pname, GL_OPERAND0_RGB) {
                set_enum(&mut c.operand_rgb[n], value, RGB_OPERANDS)
            } else if let Some(n) = argument(pname, GL_OPERAND0_ALPHA) {
                set_enum(&mut c.operand_alpha[n], value, ALPHA_OPERANDS)
            } else {
                Err(GL_INVALID_ENUM)
            }
        }
    }
}
