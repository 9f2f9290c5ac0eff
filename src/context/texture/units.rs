//! glActiveTexture: the texture unit the texture calls act on (bindings, environment,
//! coordinate generation, enables, the texture matrix stack and the current coordinates'
//! query).

use super::MAX_TEXTURE_UNITS;
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;

/// The unit GL_TEXTUREi names, when it is one of the units.
pub fn unit_of(texture: GLenum) -> Option<usize> {
    texture.checked_sub(GL_TEXTURE0).map(|u| u as usize).filter(|&u| u < MAX_TEXTURE_UNITS)
}

impl Context {
    /// glActiveTexture: GL_INVALID_ENUM beyond GL_MAX_TEXTURE_UNITS, as GL 1.3 says (Mesa,
    /// a GL 2 implementation, takes its 128 image units there; README's differences).
    pub fn active_texture(&mut self, texture: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        match unit_of(texture) {
            Some(unit) => self.textures.active = unit,
            None => self.record_error(GL_INVALID_ENUM),
        }
    }
}
