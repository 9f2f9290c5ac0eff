//! glTexEnv and glGetTexEnv: the texture environment of the active unit.

use crate::context::plans::Derived;
use crate::context::get::{ValueKind, Values};
use crate::context::lighting::ParamShape;
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;

const MODES: &[GLenum] = &[GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD];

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
        let env = &mut self.textures.unit_mut().env;
        let result = match (target, pname) {
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => match MODES.iter().find(|&&m| m as f32 == value) {
                Some(&mode) => Ok(env.mode = mode),
                None if value == GL_COMBINE as f32 => {
                    crate::gl::report_once("GL_COMBINE texture environments are not implemented yet");
                    Err(GL_INVALID_ENUM)
                }
                None => Err(GL_INVALID_ENUM),
            },
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) if params.len() >= 4 => Ok(env.color = std::array::from_fn(|i| params[i].clamp(0.0, 1.0))),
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
        let value = match (target, pname) {
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => Values::ints(&[env.mode as i32]),
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => Values::new(ValueKind::Normalized, &env.color.map(f64::from)),
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => Values::floats(&[env.lod_bias]),
            _ => {
                self.record_error(GL_INVALID_ENUM);
                return None;
            }
        };
        Some(value)
    }
}
