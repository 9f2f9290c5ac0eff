//! The accumulation buffer: glAccum and glClearAccum.

use super::submit;
use crate::context::command::Command;
use crate::gl::types::*;

#[no_mangle]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    submit!(Command::Accum { op, value })
}

#[no_mangle]
pub extern "C" fn glClearAccum(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    submit!(Command::ClearAccum { rgba: [red, green, blue, alpha] })
}
