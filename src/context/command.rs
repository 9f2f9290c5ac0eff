//! Every GL call that a display list records, declared once: the `command` lines of
//! src/abi/gl.api name each recordable call with its fields and the context method that carries
//! it out. From them build.rs writes the [`Command`] enum (what a display list stores) and
//! [`Command::execute`] (what both immediate mode and list playback run), included below. An
//! exported `glFoo` only converts its C arguments into a `Command` and hands it to
//! [`Context::submit`], which records it while a list is being compiled and executes it
//! otherwise (or both, under GL_COMPILE_AND_EXECUTE). So a call's immediate form and its
//! recorded form are one piece of code and cannot drift apart.
//!
//! Arguments given by pointer are read when the call is made, as GL says (a list keeps the
//! values, not the pointer). Argument errors are raised when the command executes, which is when
//! GL raises them for a compiled call too. The vertex array draws (glArrayElement, glDrawArrays,
//! glDrawElements) have no command of their own: GL compiles them as the glColor/glNormal/
//! glTexCoord/glEdgeFlag/glVertex calls they stand for, with the array data read at compile
//! time, and so does glint (see context::arrays).

use super::draw_pixels::{BitmapImage, PixelImage};
use super::eval::NewMap;
use super::texture::image::{TexImage, TexSubImage};
use super::Context;
use crate::gl::types::{GLbitfield, GLenum, GLuint};
use glam::{Mat4, Vec3, Vec4};
use std::sync::Arc;

/// Up to four float parameters of a glLight/glLightModel/glMaterial/glFog call, already converted.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Params {
    values: [f32; 4],
    len: u8,
}

impl Params {
    pub fn new(values: &[f32]) -> Params {
        let mut p = Params::default();
        for (slot, &v) in p.values.iter_mut().zip(values) {
            *slot = v;
            p.len += 1;
        }
        p
    }

    pub fn as_slice(&self) -> &[f32] {
        &self.values[..self.len as usize]
    }
}

/// glCallLists' names as offsets from the list base (converted from the C type when the call is
/// made), or the error that the call raises when it executes.
pub type ListOffsets = Result<Arc<[GLuint]>, GLenum>;

include!(concat!(env!("OUT_DIR"), "/commands.rs"));
