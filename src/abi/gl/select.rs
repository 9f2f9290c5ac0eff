//! Selection and feedback: glRenderMode, glSelectBuffer, the name stack, glFeedbackBuffer and
//! glPassThrough.

use super::super::dispatch::with_context;
use super::submit;
use crate::context::command::Command;
use crate::gl::types::*;

#[no_mangle]
pub extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    with_context(|c| c.render_mode(mode))
}

/// # Safety
/// `buffer` must hold `size` values for as long as selection mode writes to it.
#[no_mangle]
pub unsafe extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    with_context(|c| c.select_buffer(size, buffer))
}

/// # Safety
/// `buffer` must hold `size` values for as long as feedback mode writes to it.
#[no_mangle]
pub unsafe extern "C" fn glFeedbackBuffer(size: GLsizei, type_: GLenum, buffer: *mut GLfloat) {
    with_context(|c| c.feedback_buffer(size, type_, buffer))
}

#[no_mangle]
pub extern "C" fn glPassThrough(token: GLfloat) {
    submit!(Command::PassThrough { token })
}

#[no_mangle]
pub extern "C" fn glInitNames() {
    submit!(Command::InitNames {})
}

#[no_mangle]
pub extern "C" fn glLoadName(name: GLuint) {
    submit!(Command::LoadName { name })
}

#[no_mangle]
pub extern "C" fn glPushName(name: GLuint) {
    submit!(Command::PushName { name })
}

#[no_mangle]
pub extern "C" fn glPopName() {
    submit!(Command::PopName {})
}
