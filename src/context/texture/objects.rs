//! Texture objects: glGenTextures, glBindTexture, glDeleteTextures, glIsTexture,
//! glAreTexturesResident, glPrioritizeTextures.

use super::{Target, TextureObject};
use crate::context::plans::Derived;
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::{GLenum, GLuint};

impl Context {
    /// glGenTextures: `n` names no object uses, each given an object with no target yet (as
    /// Mesa does: glIsTexture answers false until it is bound).
    pub fn gen_textures(&mut self, n: i32) -> Vec<GLuint> {
        if self.refuse_inside_begin_end() {
            return Vec::new();
        }
        if n < 0 {
            self.record_error(GL_INVALID_VALUE);
            return Vec::new();
        }
        let objects = &mut self.textures.objects;
        let mut names = Vec::new();
        let mut next: GLuint = 1;
        while names.len() < n as usize {
            if !objects.contains_key(&next) {
                objects.insert(next, TextureObject::new(None));
                names.push(next);
            }
            match next.checked_add(1) {
                Some(after) => next = after,
                None => break,
            }
        }
        names
    }

    /// glBindTexture: a name's first binding gives it its target; binding it to another target
    /// is GL_INVALID_OPERATION.
    pub fn bind_texture(&mut self, target: GLenum, name: GLuint) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let target = match Target::from_gl(target) {
            Some((target, false)) => target,
            _ => return self.record_unsupported_target(target),
        };
        if name != 0 {
            let object = self.textures.objects.entry(name).or_insert_with(|| TextureObject::new(None));
            match object.target {
                None => object.target = Some(target),
                Some(t) if t != target => return self.record_error(GL_INVALID_OPERATION),
                Some(_) => {}
            }
        }
        self.textures.unit_mut().bound[target.index()] = name;
        self.invalidate(Derived::All);
    }

    /// A texture target the call does not take: GL_INVALID_ENUM.
    pub(super) fn record_unsupported_target(&mut self, _target: GLenum) {
        self.record_error(GL_INVALID_ENUM)
    }

    /// glDeleteTextures: a bound name reverts to the target's default object, on every unit.
    pub fn delete_textures(&mut self, names: &[GLuint], n: i32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if n < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        for &name in names {
            if name == 0 || self.textures.objects.remove(&name).is_none() {
                continue;
            }
            for bound in self.textures.units.iter_mut().flat_map(|unit| &mut unit.bound) {
                if *bound == name {
                    *bound = 0;
                }
            }
        }
        self.invalidate(Derived::All);
    }

    /// glIsTexture: a name that has been bound and not deleted.
    pub fn is_texture(&mut self, name: GLuint) -> bool {
        if self.refuse_inside_begin_end() {
            return false;
        }
        self.textures.objects.get(&name).is_some_and(|o| o.target.is_some())
    }

    /// glAreTexturesResident: every texture is resident (GL_TRUE, `residences` untouched),
    /// as on Mesa; a name of no texture is GL_INVALID_VALUE.
    pub fn are_textures_resident(&mut self, names: &[GLuint], n: i32) -> bool {
        if self.refuse_inside_begin_end() {
            return false;
        }
        if n < 0 || names.iter().any(|&name| name == 0 || !self.textures.objects.contains_key(&name)) {
            self.record_error(GL_INVALID_VALUE);
            return false;
        }
        true
    }

    /// glPrioritizeTextures: each priority clamped to [0, 1]; names of no texture are skipped.
    pub fn prioritize_textures(&mut self, names: &[GLuint], priorities: &[f32], n: i32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if n < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        for (name, priority) in names.iter().zip(priorities) {
            if let Some(object) = self.textures.objects.get_mut(name).filter(|_| *name != 0) {
                object.params.priority = priority.clamp(0.0, 1.0);
            }
        }
    }
}
